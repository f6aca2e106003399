// The case files of examples/ as compiled into the binaries (examples/CMakeLists.txt). Each is the protobuf
// JSON form of a fsdyn.v1.RunSpec; its name is its path under examples/ without ".json" ("rig/seed_nominal").
#pragma once

#include <string_view>
#include <vector>

namespace fsdyn::examples {

struct EmbeddedExample {
  std::string_view name;
  std::string_view json;
};

const std::vector<EmbeddedExample>& embedded_examples();

}  // namespace fsdyn::examples
