#include "server/http_results_routes.h"

#include <httplib.h>

#include <cmath>
#include <sstream>

#include "results/csv_export.h"
#include "results/hdf5_export.h"
#include "results/render.h"
#include "results/run_data.h"
#include "results/view.h"
#include "results/vof_slice.h"
#include "server/http_util.h"
#include "server/run_service.h"

namespace fsdyn::server {

namespace {

// A finite number query parameter, or a violation named after it.
void number_param(const httplib::Request& req, const char* name, double* out, std::vector<FieldViolation>& bad) {
  if (!req.has_param(name)) return;
  const std::string s = req.get_param_value(name);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) bad.push_back({name, "must be a finite number, got \"" + s + "\""});
  else *out = v;
}

void int_param(const httplib::Request& req, const char* name, int* out, std::vector<FieldViolation>& bad) {
  double v = *out;
  const std::size_t before = bad.size();
  number_param(req, name, &v, bad);
  if (bad.size() != before) return;
  if (v != std::floor(v) || std::abs(v) > 1e6) bad.push_back({name, "must be an integer"});
  else *out = static_cast<int>(v);
}

// GetRun + ReadTimeHistory (all channels; decimated to max_points when > 0).
std::optional<Status> load(RunService& service, const std::string& id, int max_points, results::RunData* out) {
  fsdyn::v1::GetRunRequest g;
  g.set_id(id);
  auto run = service.get_run(g);
  if (!run.ok()) return run.status();
  fsdyn::v1::ReadTimeHistoryRequest h;
  h.set_id(run.value().id());
  h.set_max_points(max_points);
  auto history = service.read_time_history(h);
  if (!history.ok()) return history.status();
  *out = results::make_run_data(run.value(), history.value());
  return std::nullopt;
}

std::vector<FieldViolation> query_names(const FieldViolations& v) {
  std::vector<FieldViolation> out;
  for (const auto& x : v.list()) {
    std::string f = x.field;
    if (f == "x_scale") f = "t_scale";
    else if (f == "y_scale") f = "scale";
    else if (f == "kind" || f == "spec" || f == "history" || f == "runs") f = "id";
    else f = f.substr(0, f.find('['));
    out.push_back({f, x.description});
  }
  return out;
}

// The volume-fraction slice of one of the run's field files (?view=vof&artifact=NAME[&array=A][&layer=K]).
void send_vof_slice(RunService& service, const httplib::Request& req, httplib::Response& res, results::ImageFormat format) {
  std::vector<FieldViolation> bad;
  results::VofSliceOptions o;
  int_param(req, "width", &o.width, bad);
  int_param(req, "height", &o.height, bad);
  int_param(req, "layer", &o.k, bad);
  o.title = req.get_param_value("title");
  if (req.has_param("array")) o.array = req.get_param_value("array");
  if (!req.has_param("artifact")) bad.push_back({"artifact", "the vof view draws a field file: name one from /artifacts"});
  if (!bad.empty()) return send_error(res, api::invalid_argument("bad query parameters", bad));
  fsdyn::v1::ReadRunArtifactRequest a;
  a.set_id(req.matches[1]);
  a.set_name(req.get_param_value("artifact"));
  auto file = service.read_run_artifact(a);
  if (!file.ok()) return send_error(res, file.status());
  FieldViolations v;
  std::optional<results::Figure> figure;
  if (auto image = results::parse_vti(file.value().content(), "artifact", v)) figure = results::vof_slice(*image, o, v);
  if (!figure) return send_error(res, api::invalid_argument("cannot draw this slice", query_names(v)));
  res.set_content(results::render(*figure, format), results::mime_type(format));
}

}  // namespace

void install_results_routes(httplib::Server& s, RunService& service) {
  s.Get(R"(/v1/runs/([^/:]+)/plot\.(svg|png|pdf))", [&service](const httplib::Request& req, httplib::Response& res) {
    const auto format = results::image_format_of(req.matches[2]);
    if (req.get_param_value("view") == "vof") return send_vof_slice(service, req, res, *format);
    results::ViewRequest r;
    std::vector<FieldViolation> bad;
    r.channels = split_csv(req.get_param_value("channels"));
    r.x_channel = req.get_param_value("x");
    if (req.has_param("view")) r.view = req.get_param_value("view");
    r.title = req.get_param_value("title");
    for (const auto& t : split_csv(req.get_param_value("times"))) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) bad.push_back({"times", "must be finite numbers, got \"" + t + "\""});
      else r.times.push_back(v);
    }
    number_param(req, "t_scale", &r.x_scale, bad);
    number_param(req, "scale", &r.y_scale, bad);
    int_param(req, "width", &r.width, bad);
    int_param(req, "height", &r.height, bad);
    std::vector<std::string> ids = {req.matches[1]};
    for (const auto& id : split_csv(req.get_param_value("runs"))) ids.push_back(id);
    if (ids.size() > 16) bad.push_back({"runs", "at most 15 further runs in one plot"});
    if (!bad.empty()) return send_error(res, api::invalid_argument("bad query parameters", bad));
    // Line plots need no more than a few points per pixel column; other views read every sample.
    const bool line = r.view == "line" || (r.view == "auto" && !r.channels.empty());
    const int max_points = line ? 4 * (r.width > 0 ? r.width : 800) : 0;
    std::vector<results::RunData> runs(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (auto e = load(service, ids[i], max_points, &runs[i])) return send_error(res, *e);
    FieldViolations v;
    const auto figure = results::make_view(runs, r, v);
    if (!figure) return send_error(res, api::invalid_argument("cannot draw this plot", query_names(v)));
    res.set_content(results::render(*figure, *format), results::mime_type(*format));
  });
  s.Get(R"(/v1/runs/([^/:]+)/artifacts)", [&service](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::ListRunArtifactsRequest r;
    r.set_id(req.matches[1]);
    auto list = service.list_run_artifacts(r);
    if (!list.ok()) return send_error(res, list.status());
    res.set_content(to_json(list.value()), "application/json");
  });
  // Raw bytes (not the base64 of the JSON mapping): a .vti or .pvd that ParaView opens as downloaded. The
  // name matches anything, '/' and newlines included (the path arrives percent-decoded, "..%2F.." as "../.."), so that
  // ReadRunArtifact refuses a bad name with 400 naming the field instead of a 404 "no route".
  s.Get(R"(/v1/runs/([^/:]+)/artifacts/([\s\S]+))", [&service](const httplib::Request& req, httplib::Response& res) {
    fsdyn::v1::ReadRunArtifactRequest r;
    r.set_id(req.matches[1]);
    r.set_name(req.matches[2]);
    auto file = service.read_run_artifact(r);
    if (!file.ok()) return send_error(res, file.status());
    res.set_header("Content-Disposition", "attachment; filename=\"" + file.value().name() + "\"");
    res.set_content(std::move(*file.value().mutable_content()), "application/octet-stream");
  });
  s.Get(R"(/v1/runs/([^/:]+)/export\.(h5|csv))", [&service](const httplib::Request& req, httplib::Response& res) {
    results::RunData run;
    if (auto e = load(service, req.matches[1], 0, &run)) return send_error(res, *e);
    const std::string id = run.run.id();
    if (req.matches[2] == "csv") {
      res.set_header("Content-Disposition", "attachment; filename=\"" + id + ".csv\"");
      res.set_content(results::csv_text(run), "text/csv");
      return;
    }
    std::string error;
    std::string bytes = results::hdf5_bytes(run, &error);
    if (!error.empty()) return send_error(res, api::internal(error));
    res.set_header("Content-Disposition", "attachment; filename=\"" + id + ".h5\"");
    res.set_content(std::move(bytes), "application/x-hdf5");
  });
}

}  // namespace fsdyn::server
