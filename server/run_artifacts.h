// The files a run's solver writes into its artifact folder (<artifact root>/<run id>: the slosh solver's VTK
// fields and their .pvd series), listed and read for ListRunArtifacts / ReadRunArtifact, and removed with the
// run. The folder is the executor's (ExecutorOptions::artifact_root); nothing here knows about owners: the
// RunService checks that the caller may see the run before it calls these.
#pragma once

#include <cstdint>
#include <string>

#include "fsdyn/v1/runs.pb.h"
#include "base/status_or.h"
#include "server/api_status.h"

namespace fsdyn::server {

// Regular files directly in `dir`, by name. An absent folder (artifacts off, or a run that wrote none) is an
// empty list.
fsdyn::v1::ListRunArtifactsResponse list_artifact_files(const std::string& dir);

// One file's bytes. INVALID_ARGUMENT (field `name`) for an empty name, one with '/' or "..", or a name that is
// not a regular file's; NOT_FOUND when absent; RESOURCE_EXHAUSTED (413) above `max_bytes`.
StatusOr<fsdyn::v1::RunArtifact> read_artifact_file(const std::string& dir, const std::string& name,
                                                     int64_t max_bytes);

// Removes the folder and what is in it; an absent folder is fine. Returns false when something stayed.
bool remove_artifact_files(const std::string& dir);

}  // namespace fsdyn::server
