#include "server/token_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace fsdyn::server {

namespace {

bool token_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '~' || c == '+' || c == '/' ||
         c == '=' || c == '-';
}
bool user_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '@' || c == '-'; }

// Equal in time that depends only on the lengths, not on where the first difference is.
bool constant_time_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

bool TokenTable::parse(std::string_view text, const std::string& source, std::vector<std::string>* errors) {
  const size_t errors_before = errors->size();
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  std::vector<TokenEntry> parsed;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (f.size() != 3) {
      errors->push_back(where + "expected 3 fields 'token user role', found " + std::to_string(f.size()));
      continue;
    }
    bool ok = true;
    if (f[0].size() < 16 || !std::all_of(f[0].begin(), f[0].end(), token_char)) {
      errors->push_back(where + "token: must be at least 16 characters of [A-Za-z0-9._~+/=-]");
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
    const auto same = [&](const TokenEntry& e) { return e.token == f[0]; };
    if (ok && std::any_of(parsed.begin(), parsed.end(), same)) {
      errors->push_back(where + "token: repeats an earlier line's token");
      ok = false;
    } else if (ok && std::any_of(entries_.begin(), entries_.end(), same)) {
      errors->push_back(where + "token: is already given (--token, or an earlier file)");
      ok = false;
    }
    if (ok) parsed.push_back({f[0], f[1], f[2] == "admin"});
  }
  if (errors->size() != errors_before) return false;
  entries_.insert(entries_.end(), parsed.begin(), parsed.end());
  return true;
}

bool TokenTable::load_file(const std::string& path, std::vector<std::string>* errors, std::vector<std::string>* warnings) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    errors->push_back("token file " + path + ": cannot be read (does it exist?)");
    return false;
  }
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    warnings->push_back("token file " + path + " has mode " + mode +
                        ": group or others may read the tokens; chmod 600 it");
  }
  std::ifstream in(path);
  if (!in) {
    errors->push_back("token file " + path + ": cannot be opened");
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const size_t before = entries_.size();
  if (!parse(text.str(), path, errors)) return false;
  if (entries_.size() == before) {
    errors->push_back("token file " + path + ": holds no token (every call would be refused)");
    return false;
  }
  return true;
}

void TokenTable::add_admin_token(const std::string& token) {
  if (!token.empty()) entries_.push_back({token, "admin", true});
}

std::optional<Caller> TokenTable::authenticate(std::string_view authorization) const {
  constexpr std::string_view kScheme = "Bearer ";
  if (authorization.substr(0, kScheme.size()) != kScheme) return std::nullopt;
  const std::string_view token = authorization.substr(kScheme.size());
  const TokenEntry* found = nullptr;
  for (const auto& e : entries_)
    if (constant_time_equal(e.token, token) && found == nullptr) found = &e;
  if (found == nullptr) return std::nullopt;
  return Caller{found->user, found->admin, found->user};
}

}  // namespace fsdyn::server
