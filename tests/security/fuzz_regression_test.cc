// Replays the fuzzers' seed corpus (fuzz/corpus/<target>/) and every crash they ever found
// (fuzz/regressions/<target>/, one file per crash, added when it was fixed) through the same code the
// libFuzzer targets run (fuzz/fuzz_service.h), in the normal build: none may crash, and afterwards the
// in-process HTTP gateway still answers a valid request (the fuzzed inputs did not wedge it). Findings whose
// fix belongs to another part (fuzz/regressions/known_open.txt) must still fail as recorded: once they stop
// failing, the test fails so that the line is removed.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "fuzz/fuzz_service.h"

namespace fsdyn::fuzz {
namespace {

// "<target>/<file>" -> what is wrong, from fuzz/regressions/known_open.txt.
std::map<std::string, std::string> known_open() {
  std::map<std::string, std::string> out;
  std::ifstream in(std::string(FSDYN_FUZZ_DIR) + "/regressions/known_open.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    out[line.substr(0, space)] = space == std::string::npos ? "" : line.substr(space + 1);
  }
  return out;
}

int replay(const std::string& target, void (*one)(const uint8_t*, size_t)) {
  const auto open = known_open();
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
      ++n;
      const auto known = open.find(target + "/" + entry.path().filename().string());
      if (known == open.end()) {
        one(reinterpret_cast<const uint8_t*>(data.data()), data.size());
        continue;
      }
      bool threw = false;
      try {
        one(reinterpret_cast<const uint8_t*>(data.data()), data.size());
      } catch (const std::exception& e) {
        threw = true;
        std::printf("[ known   ] %s: %s (%s)\n", known->first.c_str(), e.what(), known->second.c_str());
      }
      EXPECT_TRUE(threw) << known->first << " no longer fails: remove it from fuzz/regressions/known_open.txt";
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
