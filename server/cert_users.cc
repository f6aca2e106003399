#include "server/cert_users.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace fsdyn::server {

namespace {
bool user_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '@' || c == '-'; }
bool cn_char(char c) { return c > 0x20 && c < 0x7f; }
}  // namespace

bool CertUserTable::parse(std::string_view text, const std::string& source, std::vector<std::string>* errors) {
  const size_t errors_before = errors->size();
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  std::map<std::string, Caller, std::less<>> parsed;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (f.size() != 3) {
      errors->push_back(where + "expected 3 fields 'common-name user role', found " + std::to_string(f.size()));
      continue;
    }
    bool ok = true;
    if (f[0].size() > 64 || !std::all_of(f[0].begin(), f[0].end(), cn_char)) {
      errors->push_back(where + "common name: must be 1-64 printable characters without spaces");
      ok = false;
    }
    if (f[1].size() > 64 || !std::all_of(f[1].begin(), f[1].end(), user_char)) {
      errors->push_back(where + "user '" + f[1] + "': must be 1-64 characters of [A-Za-z0-9._@-]");
      ok = false;
    }
    if (f[2] != "user" && f[2] != "admin") {
      errors->push_back(where + "role '" + f[2] + "': must be user or admin");
      ok = false;
    }
    if (ok && (parsed.count(f[0]) || users_.count(f[0]))) {
      errors->push_back(where + "common name '" + f[0] + "': repeats an earlier line's");
      ok = false;
    }
    if (ok) parsed.emplace(f[0], Caller{f[1], f[2] == "admin", f[1]});
  }
  if (errors->size() != errors_before) return false;
  users_.merge(parsed);
  return true;
}

bool CertUserTable::load_file(const std::string& path, std::vector<std::string>* errors) {
  std::ifstream in(path);
  if (!in) {
    errors->push_back("cert-users file " + path + ": cannot be read (does it exist?)");
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const size_t before = users_.size();
  if (!parse(text.str(), path, errors)) return false;
  if (users_.size() == before) {
    errors->push_back("cert-users file " + path + ": maps no certificate (every call without a token would be refused)");
    return false;
  }
  return true;
}

std::optional<Caller> CertUserTable::find(std::string_view common_name) const {
  auto it = users_.find(common_name);
  if (it == users_.end()) return std::nullopt;
  return it->second;
}

}  // namespace fsdyn::server
