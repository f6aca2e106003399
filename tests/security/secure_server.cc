#include "tests/security/secure_server.h"

#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fsdyn::security {

std::string write_token_file(const std::string& dir) {
  const std::string path = dir + "/tokens";
  std::ofstream out(path);
  out << "# test tokens: token user role\n"
      << kAliceToken << " alice user\n"
      << kBobToken << " bob user\n"
      << kAdminToken << " root admin\n";
  out.close();
  ::chmod(path.c_str(), 0600);
  return path;
}

namespace {
// The openssl binary: run_command does not search PATH.
std::string openssl_path() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (size_t begin = 0; begin <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string candidate = dirs.substr(begin, end - begin) + "/openssl";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return "/usr/bin/openssl";
}

bool openssl(const std::vector<std::string>& args, const std::string& dir, std::string* error) {
  std::vector<std::string> argv{openssl_path()};
  argv.insert(argv.end(), args.begin(), args.end());
  auto r = fsdyn::integration::run_command(argv, {{"OPENSSL_CONF", "/dev/null"}, {"RANDFILE", dir + "/.rnd"}},
                                           std::chrono::milliseconds(60000));
  if (r.exit_code == 0) return true;
  *error = "openssl";
  for (const auto& a : args) *error += " " + a;
  *error += " failed (" + std::to_string(r.exit_code) + "): " + r.err;
  return false;
}

// A key and a certificate signed by ca (self-signed when ca is empty).
bool issue(const std::string& dir, const std::string& name, const std::string& subject, const std::string& ca,
           const std::string& ext, std::string* error) {
  const std::string key = dir + "/" + name + ".key", pem = dir + "/" + name + ".pem";
  if (ca.empty()) {
    return openssl({"req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes", "-keyout",
                    key, "-out", pem, "-days", "2", "-subj", subject, "-addext", "basicConstraints=critical,CA:TRUE",
                    "-addext", "keyUsage=critical,keyCertSign,cRLSign"},
                   dir, error);
  }
  const std::string csr = dir + "/" + name + ".csr", extfile = dir + "/" + name + ".ext";
  std::ofstream(extfile) << ext << "\n";
  return openssl({"req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes", "-keyout", key, "-out",
                  csr, "-subj", subject},
                 dir, error) &&
         openssl({"x509", "-req", "-in", csr, "-CA", dir + "/" + ca + ".pem", "-CAkey", dir + "/" + ca + ".key",
                  "-CAcreateserial", "-out", pem, "-days", "2", "-extfile", extfile},
                 dir, error);
}
}  // namespace

bool make_pki(const std::string& base, Pki* pki, std::string* error) {
  const std::string dir = base + "/pki";
  std::filesystem::create_directories(dir);
  ::chmod(dir.c_str(), 0700);
  const std::string server_ext = "subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth";
  const std::string client_ext = "extendedKeyUsage=clientAuth";
  if (!issue(dir, "ca", "/CN=fsdyn test CA", "", "", error) ||
      !issue(dir, "server", "/CN=localhost", "ca", server_ext, error) ||
      !issue(dir, "client", "/CN=alice", "ca", client_ext, error) ||
      !issue(dir, "other_ca", "/CN=rogue CA", "", "", error) ||
      !issue(dir, "other_client", "/CN=mallory", "other_ca", client_ext, error))
    return false;
  *pki = Pki{dir + "/ca.pem",     dir + "/server.pem",   dir + "/server.key",       dir + "/client.pem",
             dir + "/client.key", dir + "/other_ca.pem", dir + "/other_client.pem", dir + "/other_client.key"};
  return true;
}

std::unique_ptr<fsdyn::client::Connection> connect(const fsdyn::integration::ServerProcess& server,
                                                   const std::string& token, const std::string& ca_file,
                                                   const std::string& cert, const std::string& key) {
  fsdyn::client::ConnectionOptions o;
  o.address = server.grpc_address();
  o.token = token;
  o.ca_file = ca_file;
  o.cert_file = cert;
  o.key_file = key;
  o.call_timeout = std::chrono::milliseconds(10000);
  return std::make_unique<fsdyn::client::Connection>(o);
}

std::string create_example(fsdyn::client::Connection& conn, const std::string& example) {
  fsdyn::v1::CreateRunRequest r;
  r.set_example(example);
  fsdyn::v1::Run run;
  auto ctx = conn.context();
  const grpc::Status s = conn.runs().CreateRun(ctx.get(), r, &run);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return run.id();
}

std::map<std::string, int64_t> read_metrics(int http_port) {
  httplib::Client http("127.0.0.1", http_port);
  http.set_read_timeout(5);
  std::map<std::string, int64_t> out;
  auto res = http.Get("/metrics", {{"Authorization", std::string("Bearer ") + kAdminToken}});
  if (!res || res->status != 200) return out;
  std::istringstream in(res->body);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;  // HELP and TYPE lines
    std::istringstream fields(line);
    std::string name;
    int64_t value = 0;
    if (fields >> name >> value) out[name] = value;
  }
  return out;
}

}  // namespace fsdyn::security
