// The ListRuns filter language: the AIP-160 subset fsdyn supports, parsed into a storage::RunQuery.
//
//   filter     := term ( "AND" term )*
//   term       := field op value
//   field      := "kind" | "state" | "labels." KEY | "create_time" | "priority"
//   op         := "=" | "!=" (kind only... see below) | ">" | "<" | ">=" | "<="
//   value      := "quoted string" | bare_word | RFC 3339 timestamp (quoted)
//
// kind = X; state = S (repeatable: several state terms mean any of them); labels.k = "v";
// create_time > T, create_time < T (RFC 3339, e.g. "2026-01-01T00:00:00Z"); priority >= N.
// Anything else is INVALID_ARGUMENT naming the offending part. Literals are bound as parameters by the store,
// never spliced into SQL.
#pragma once

#include <string>

#include "storage/store.h"

namespace fsdyn::server {

// Parse `filter` and `order_by` into `query`: Ok, or INVALID_ARGUMENT with the problem as the violation of
// the field `filter` (`order_by`) and the message "filter: <problem>".
Status parse_run_filter(const std::string& filter, storage::RunQuery* query);
Status parse_run_order(const std::string& order_by, storage::RunQuery* query);

// RFC 3339 UTC timestamp to microseconds since the epoch; false if malformed.
bool parse_rfc3339(const std::string& text, storage::Micros* out);

}  // namespace fsdyn::server
