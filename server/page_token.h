// Opaque, URL-safe page tokens for ListRuns (AIP-158): the sort key of the last run of a page (keyset paging,
// storage::RunCursor) bound to a hash of the filter and order_by it was made for, so a token reused with other
// parameters, or edited, is refused. A keyset token stays right when runs are added or deleted between pages:
// the next page starts after that run, where an offset would repeat or skip runs.
#pragma once

#include <string>

#include "storage/store.h"

namespace fsdyn::server {

std::string encode_page_token(const std::string& query_key, const storage::RunCursor& after);
bool decode_page_token(const std::string& token, const std::string& query_key, storage::RunCursor* after);

}  // namespace fsdyn::server
