// Conversions between the store's RunRecord (transport-free) and the API's fsdyn.v1.Run.
#pragma once

#include <vector>

#include "fsdyn/v1/runs.pb.h"
#include "storage/store.h"

namespace fsdyn::server {

// The API form of a stored run, with its channels. Spec and summary are decoded from their stored bytes.
fsdyn::v1::Run to_api_run(const storage::RunRecord& record, const std::vector<storage::ChannelRecord>& channels);

storage::Micros now_micros();
google::protobuf::Timestamp to_timestamp(storage::Micros us);

}  // namespace fsdyn::server
