// HDF5 export of a run (issue 9, Build 4) through the HDF5 C library (https://www.hdfgroup.org). Layout:
//   /                     attributes run_id, kind, title, state, create_time, end_time (RFC 3339 strings),
//                         spec_json (the run's RunSpec in the protobuf JSON mapping, proto field names)
//   /time                 float64 [N], s: the time axis the channels share (a run's samples share one axis,
//                         solvers/common/solver_context.h), absent when they do not
//   /channels/<name>      float64 [N], one dataset per channel, attributes unit, description, time (the path of
//                         its time dataset: "/time", or "/times/<name>" when it has its own axis)
//   /summary              attributes: one per summary entry (float64, or string for text entries) and
//                         "<key>.unit" (string) when the entry has a unit
// Values are written bit for bit (H5T_IEEE_F64LE); h5dump -m %.17g prints them back exactly.
//
// Thread safety: the HDF5 library is built without thread safety on Debian (serial); write_hdf5 holds a
// process-wide mutex.
#pragma once

#include <string>

#include "results/run_data.h"

namespace fsdyn::results {

// Writes `run` to `path` (created or truncated). Returns "" or the error message (naming the file).
std::string write_hdf5(const RunData& run, const std::string& path);

// The same file as bytes (written to a temporary file and read back), for HTTP responses. On failure returns
// "" and sets *error.
std::string hdf5_bytes(const RunData& run, std::string* error);

}  // namespace fsdyn::results
