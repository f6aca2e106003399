// What the HTTP routes of the gateway (http_gateway.cc) and of results (http_results_routes.cc) share: the
// error answer (AIP-193 JSON with the status matching the gRPC code, docs/api.md "Errors"), message JSON and
// the comma-separated query lists (channels=a,b).
#pragma once

#include <google/protobuf/message.h>
#include <google/protobuf/util/json_util.h>
#include <httplib.h>

#include <sstream>
#include <string>
#include <vector>

#include "server/api_status.h"
#include "server/status_mapping.h"

namespace fsdyn::server {

inline void send_error(httplib::Response& res, const Status& e) {
  const HttpError answer = to_http(e);
  res.status = answer.status;
  res.set_content(answer.body, "application/json");
}

// A message in the protobuf JSON mapping, every primitive field printed (also zeros), as every route answers.
inline std::string to_json(const google::protobuf::Message& m) {
  google::protobuf::util::JsonPrintOptions o;
  o.always_print_primitive_fields = true;
  std::string out;
  (void)google::protobuf::util::MessageToJsonString(m, &out, o);
  return out;
}

// "a,,b" -> {"a", "b"}: empty items are dropped.
inline std::vector<std::string> split_csv(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, ','))
    if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace fsdyn::server
