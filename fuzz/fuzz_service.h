// What the fuzz targets (fuzz/fuzz_*.cc) and their regression test (tests/security/fuzz_regression_test.cc)
// run on one input: one function per target, over one in-process server made on first use (a store in a
// temporary directory, an idle worker pool, RunService, and an HttpGateway with a token table on a loopback
// port). Built into the fuzzers (clang, libFuzzer) and into the regression test (the normal build).
//
// Thread safety: the server is made once (function-local static); the functions may be called from any thread.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fsdyn::fuzz {

// A bearer token the gateway knows (user "fuzz", role user), for inputs that want to reach the routes.
inline constexpr const char* kFuzzToken = "fuzz-token-0123456789abcdef";

// Case-file text through client::parse_strict_json, then RunService validation (validate_only).
void one_case_file(const uint8_t* data, size_t size);
// A CreateRunRequest JSON body as the HTTP gateway parses it, then RunService validation (validate_only).
void one_spec_json(const uint8_t* data, size_t size);
// Raw bytes as an HTTP request to the in-process gateway; waits for its answer or for it to hang up.
void one_http_request(const uint8_t* data, size_t size);

}  // namespace fsdyn::fuzz
