// HTTP routes for results people look at (issue 9, Build 5; docs/api.md "Plots and exports"), so another
// service can embed a run's pictures or fetch its data in a file format:
//   GET /v1/runs/{id}/plot.svg|png|pdf   ?channels=a,b &x=CH &runs=ID2,ID3 (overlaid) &view=auto|line|map|
//                                        shapes|surface &times=t1,t2 &width=W &height=H &title=T
//                                        &t_scale=S &scale=S
//                                        view=vof &artifact=NAME &array=A &layer=K: a field file's slice
//   GET /v1/runs/{id}/export.h5|csv      the run as HDF5 (results/hdf5_export.h) or wide CSV
//   GET /v1/runs/{id}/artifacts          ListRunArtifacts as JSON
//   GET /v1/runs/{id}/artifacts/{name}   ReadRunArtifact as raw bytes (a .vti/.pvd ParaView opens)
// Data come through RunService's public API (get_run, read_time_history), so authentication and owner
// scoping are those of every other route. Line plots read at most 4 points per pixel column (the server's
// min/max decimation keeps peaks); other views and exports read every sample.
//
// Errors: {"error": ...} JSON with field violations named by the query parameter (400), the run's own
// error otherwise (404 unknown run, ...).
// Thread safety: handlers run concurrently on the gateway's pool; RunService is thread-safe and rendering
// is per request.
#pragma once

namespace httplib {
class Server;
}

namespace fsdyn::server {

class RunService;

void install_results_routes(httplib::Server& server, RunService& service);

}  // namespace fsdyn::server
