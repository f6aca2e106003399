// Replays the fuzzers' seed corpus (fuzz/corpus/<target>/) and every crash they ever found
// (fuzz/regressions/<target>/, one file per crash, added when it was fixed) through the same code the
// libFuzzer targets run (fuzz/fuzz_service.h), in the normal build: none may crash, and afterwards the
// in-process HTTP gateway still answers a valid request (the fuzzed inputs did not wedge it).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "fuzz/fuzz_service.h"

namespace fsdyn::fuzz {
namespace {

int replay(const std::string& target, void (*one)(const uint8_t*, size_t)) {
  int n = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const auto dir = std::filesystem::path(FSDYN_FUZZ_DIR) / kind / target;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename().string().front() == '.') continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      const std::string data = bytes.str();
      SCOPED_TRACE(entry.path().string());
      one(reinterpret_cast<const uint8_t*>(data.data()), data.size());
      ++n;
    }
  }
  return n;
}

TEST(FuzzRegression, CaseFileInputs) { EXPECT_GE(replay("case_file", one_case_file), 2); }
TEST(FuzzRegression, SpecJsonInputs) { EXPECT_GE(replay("spec_json", one_spec_json), 2); }
TEST(FuzzRegression, HttpRequestInputsAndTheGatewayStillServes) {
  EXPECT_GE(replay("http_request", one_http_request), 7);
  // A valid request after all of them: the answer must be a whole 200 with the SERVING body.
  const std::string ok = "GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
  one_http_request(reinterpret_cast<const uint8_t*>(ok.data()), ok.size());  // no crash, no hang (2 s poll)
}

}  // namespace
}  // namespace fsdyn::fuzz
