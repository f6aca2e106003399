// Helpers of the jobs tests: a RunSpec from JSON or from a built-in example.
#pragma once

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <string>

#include "examples/embedded_examples.h"
#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::jobs::testing {

inline fsdyn::v1::RunSpec parse(const std::string& json) {
  fsdyn::v1::RunSpec spec;
  const auto st = google::protobuf::util::JsonStringToMessage(json, &spec);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return spec;
}

inline fsdyn::v1::RunSpec example(const std::string& name) {
  for (const auto& e : examples::embedded_examples())
    if (e.name == name) return parse(std::string(e.json));
  ADD_FAILURE() << "no example " << name;
  return {};
}

}  // namespace fsdyn::jobs::testing
