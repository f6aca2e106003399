// Opaque, URL-safe page tokens for ListRuns (AIP-158): the offset of the next page bound to a hash of the
// filter and order_by it was made for, so a token reused with other parameters is refused.
#pragma once

#include <cstdint>
#include <string>

namespace fsdyn::server {

std::string encode_page_token(const std::string& query_key, int64_t offset);
bool decode_page_token(const std::string& token, const std::string& query_key, int64_t* offset);

}  // namespace fsdyn::server
