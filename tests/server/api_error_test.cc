// ApiError -> gRPC status details and HTTP JSON (AIP-193): the violations survive both encodings.
#include "server/api_error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace fsdyn::server {
namespace {

TEST(ApiError, GrpcDetailsCarryEveryFieldViolation) {
  auto e = ApiError::invalid_argument("bad", {{"rig.p", "must be > 0"}, {"rig.r", "must be finite"}});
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

TEST(ApiError, HttpJsonHasStatusCodeAndDetails) {
  auto e = ApiError::resource_exhausted("max_cells", "too many \"cells\"", 413);
  auto j = nlohmann::json::parse(to_http_json(e));
  EXPECT_EQ(j["error"]["code"], 413);
  EXPECT_EQ(j["error"]["status"], "RESOURCE_EXHAUSTED");
  EXPECT_EQ(j["error"]["message"], "too many \"cells\"");
  bool quota = false;
  for (const auto& d : j["error"]["details"])
    if (d["@type"] == "type.googleapis.com/google.rpc.QuotaFailure") quota = d["violations"][0]["subject"] == "max_cells";
  EXPECT_TRUE(quota);
}

TEST(ApiError, CanonicalHttpMapping) {
  EXPECT_EQ(http_status_for(grpc::StatusCode::NOT_FOUND), 404);
  EXPECT_EQ(http_status_for(grpc::StatusCode::UNAUTHENTICATED), 401);
  EXPECT_EQ(http_status_for(grpc::StatusCode::RESOURCE_EXHAUSTED), 429);
  EXPECT_EQ(http_status_for(grpc::StatusCode::UNAVAILABLE), 503);
}

}  // namespace
}  // namespace fsdyn::server
