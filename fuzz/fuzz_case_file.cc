// libFuzzer target case_file: one input through fsdyn::fuzz::one_case_file (fuzz/fuzz_service.h says what it exercises).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_service.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fsdyn::fuzz::one_case_file(data, size);
  return 0;
}
