// TokenTable maps bearer tokens to users and roles: the server's authentication (docs/operations.md
// "Authentication"). It is read from a token file (--token-file), one token a line:
//
//   # comment
//   <token> <user> <role>        role: user | admin
//
// and/or holds the single token of --token (user "admin", role admin). Rules checked on load, all at once,
// each named by file and line: three fields; a token of at least 16 characters of [A-Za-z0-9._~+/=-] and not
// repeated; a user of 1-64 characters of [A-Za-z0-9._@-]; a role user or admin. A file that group or others
// may read is accepted with a warning (tokens are secrets: chmod 600).
//
// Thread safety: immutable after loading; authenticate() may be called from any thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/caller.h"
#include "server/cert_users.h"

namespace fsdyn::server {

struct TokenEntry {
  std::string token;
  std::string user;
  bool admin = false;
};

class TokenTable {
 public:
  // Parses token-file text; `source` names it in errors ("FILE:LINE: ..."). Appends every problem to
  // *errors and returns false when there is any.
  bool parse(std::string_view text, const std::string& source, std::vector<std::string>* errors);
  // Reads and parses the file; a permission problem goes to *warnings, an unreadable file to *errors.
  bool load_file(const std::string& path, std::vector<std::string>* errors, std::vector<std::string>* warnings);
  // The single --token: role admin, user "admin". Any non-empty token is accepted (compatibility).
  void add_admin_token(const std::string& token);

  // Verified client certificates as users (--cert-users, server/cert_users.h).
  void set_cert_users(CertUserTable users) { cert_users_ = std::move(users); }
  bool has_cert_users() const { return !cert_users_.empty(); }
  // The caller of a call without a bearer token whose verified client certificate has this subject CN.
  std::optional<Caller> authenticate_certificate(std::string_view common_name) const { return cert_users_.find(common_name); }

  // No token and no certificate user: authentication is off.
  bool empty() const { return entries_.empty() && cert_users_.empty(); }
  size_t size() const { return entries_.size(); }

  // The caller for an "authorization" value "Bearer <token>", or nullopt. Compares against every token in
  // constant time per token, so that the answer's timing does not tell how much of a token matched.
  std::optional<Caller> authenticate(std::string_view authorization) const;

 private:
  std::vector<TokenEntry> entries_;
  CertUserTable cert_users_;
};

}  // namespace fsdyn::server
