// Status -> gRPC status details and HTTP JSON (AIP-193), the one mapping (server/status_mapping.h): the
// violations survive both encodings, and each HTTP status follows the google.api mapping of the canonical
// code, with RESOURCE_EXHAUSTED by what ran out (413, 429, 507) and UNSUPPORTED_MEDIA_TYPE 415.
#include "server/status_mapping.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "server/api_status.h"

namespace fsdyn::server {
namespace {

TEST(StatusMapping, GrpcDetailsCarryEveryFieldViolation) {
  auto e = api::invalid_argument("bad", {{"rig.p", "must be > 0"}, {"rig.r", "must be finite"}});
  grpc::Status st = to_grpc_status(e);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  google::rpc::Status rpc;
  ASSERT_TRUE(rpc.ParseFromString(st.error_details()));
  bool found = false;
  for (const auto& any : rpc.details()) {
    google::rpc::BadRequest bad;
    if (any.UnpackTo(&bad)) {
      found = true;
      ASSERT_EQ(bad.field_violations_size(), 2);
      EXPECT_EQ(bad.field_violations(1).field(), "rig.r");
    }
  }
  EXPECT_TRUE(found);
}

TEST(StatusMapping, HttpJsonHasStatusCodeAndDetails) {
  auto e = api::limit_exceeded("max_cells", "too many \"cells\"", Status::Exhaustion::kTooLarge);
  auto j = nlohmann::json::parse(to_http_json(e));
  EXPECT_EQ(j["error"]["code"], 413);
  EXPECT_EQ(j["error"]["status"], "RESOURCE_EXHAUSTED");
  EXPECT_EQ(j["error"]["message"], "too many \"cells\"");
  bool quota = false;
  for (const auto& d : j["error"]["details"])
    if (d["@type"] == "type.googleapis.com/google.rpc.QuotaFailure") quota = d["violations"][0]["subject"] == "max_cells";
  EXPECT_TRUE(quota);
}

TEST(StatusMapping, CanonicalHttpMapping) {
  EXPECT_EQ(http_status_of(Status::NotFound("x")), 404);
  EXPECT_EQ(http_status_of(Status::Unauthenticated("x")), 401);
  EXPECT_EQ(http_status_of(Status::ResourceExhausted("x")), 429);
  EXPECT_EQ(http_status_of(Status::Unavailable("x")), 503);
  // What ran out decides a RESOURCE_EXHAUSTED answer (issue 15): too large, too many, storage full.
  EXPECT_EQ(http_status_of(Status::ResourceExhausted("x", "max_cells", Status::Exhaustion::kTooLarge)), 413);
  EXPECT_EQ(http_status_of(Status::ResourceExhausted("x", "max_queued", Status::Exhaustion::kTooMany)), 429);
  EXPECT_EQ(http_status_of(Status::ResourceExhausted("x", "db_max_bytes", Status::Exhaustion::kStorageFull)), 507);
  EXPECT_EQ(http_status_of(Status::InvalidArgument("x").with_reason("UNSUPPORTED_MEDIA_TYPE")), 415);
  // The gRPC code is the canonical code itself (same numbers, google/rpc/code.proto).
  EXPECT_EQ(to_grpc_status(Status::DataLoss("x")).error_code(), grpc::StatusCode::DATA_LOSS);
  EXPECT_TRUE(to_grpc_status(Status::Ok()).ok());
}

TEST(StatusMapping, TransportErrorsKeepTheirMeaning) {
  EXPECT_EQ(http_transport_error(404, "GET", "/nope", 1024).status, 404);
  EXPECT_NE(http_transport_error(404, "GET", "/nope", 1024).body.find("NO_ROUTE"), std::string::npos);
  const HttpError big = http_transport_error(413, "POST", "/v1/runs", 1024);
  EXPECT_EQ(big.status, 413);
  EXPECT_NE(big.body.find("max_request_bytes = 1024 bytes"), std::string::npos);
  EXPECT_EQ(http_transport_error(414, "GET", "/x", 1024).status, 414);  // cpp-httplib's own status stands
}

}  // namespace
}  // namespace fsdyn::server
