// Conversions between the store's RunRecord (transport-free) and the API's fsdyn.v1.Run.
#pragma once

#include <vector>

#include "fsdyn/v1/runs.pb.h"
#include "storage/store.h"

namespace fsdyn::server {

// The API form of a stored run, with its channels. Spec and summary are decoded from their stored bytes.
fsdyn::v1::Run to_api_run(const storage::RunRecord& record, const std::vector<storage::ChannelRecord>& channels);

// The summary entries as stored bytes (a serialized fsdyn.v1.Run holding only `summary`), and back.
std::string encode_summary(const google::protobuf::RepeatedPtrField<fsdyn::v1::SummaryEntry>& entries);

storage::Micros now_micros();
google::protobuf::Timestamp to_timestamp(storage::Micros us);
storage::Micros from_timestamp(const google::protobuf::Timestamp& ts);

}  // namespace fsdyn::server
