#include "results/hdf5_export.h"

#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/time_util.h>
#include <hdf5.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unistd.h>

namespace fsdyn::results {

namespace {

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

// RAII for one HDF5 identifier.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

bool string_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) return false;
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  return H5Awrite(attr, type, padded.data()) >= 0;
}

bool double_attribute(hid_t obj, const std::string& name, double value) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return attr.ok() && H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) >= 0;
}

bool dataset(hid_t parent, const std::string& name, const std::vector<double>& values, hid_t* out_id = nullptr) {
  const hsize_t dims[1] = {values.size()};
  Id space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  const hid_t d = H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (d < 0) return false;
  const bool ok = values.empty() || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0;
  if (out_id) *out_id = d;
  else H5Dclose(d);
  return ok;
}

std::string timestamp(const google::protobuf::Timestamp& t) {
  return t.seconds() == 0 && t.nanos() == 0 ? "" : google::protobuf::util::TimeUtil::ToString(t);
}

}  // namespace

std::string write_hdf5(const RunData& r, const std::string& path) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as messages, not printed on stderr
  Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) return "cannot create HDF5 file " + path;
  std::string spec_json;
  google::protobuf::util::JsonPrintOptions jo;
  jo.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(r.run.spec(), &spec_json, jo);
  bool ok = string_attribute(file, "run_id", r.run.id()) && string_attribute(file, "kind", r.run.kind()) &&
            string_attribute(file, "title", r.run.spec().title()) &&
            string_attribute(file, "state", fsdyn::v1::Run::State_Name(r.run.state())) &&
            string_attribute(file, "create_time", timestamp(r.run.create_time())) &&
            string_attribute(file, "end_time", timestamp(r.run.end_time())) && string_attribute(file, "spec_json", spec_json);

  bool shared = !r.channels.empty();
  for (const auto& c : r.channels) shared = shared && c.t == r.channels.front().t;
  if (shared) ok = ok && dataset(file, "time", r.channels.front().t);
  Id channels(H5Gcreate2(file, "channels", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  std::optional<Id> times;
  if (!shared) times.emplace(H5Gcreate2(file, "times", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  ok = ok && channels.ok();
  for (const auto& c : r.channels) {
    hid_t d = -1;
    ok = ok && dataset(channels, c.name, c.v, &d);
    if (d < 0) break;
    Id ds(d, H5Dclose);
    ok = ok && string_attribute(ds, "unit", c.unit) && string_attribute(ds, "description", c.description);
    if (shared) {
      ok = ok && string_attribute(ds, "time", "/time");
    } else {
      ok = ok && dataset(*times, c.name, c.t) && string_attribute(ds, "time", "/times/" + c.name);
    }
  }
  Id summary(H5Gcreate2(file, "summary", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  ok = ok && summary.ok();
  for (const auto& s : r.run.summary()) {
    if (H5Aexists(summary, s.key().c_str()) > 0) continue;  // keys are unique in practice; keep the first
    ok = ok && (s.text().empty() ? double_attribute(summary, s.key(), s.number()) : string_attribute(summary, s.key(), s.text()));
    if (!s.unit().empty()) ok = ok && string_attribute(summary, s.key() + ".unit", s.unit());
  }
  if (!ok) return "writing HDF5 file " + path + " failed";
  return "";
}

std::string hdf5_bytes(const RunData& r, std::string* error) {
  static std::atomic<int> counter{0};
  const auto path = std::filesystem::temp_directory_path() /
                    ("fsdyn-export-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".h5");
  *error = write_hdf5(r, path.string());
  std::string bytes;
  if (error->empty()) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  return bytes;
}

}  // namespace fsdyn::results
