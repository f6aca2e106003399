// CertUserTable maps the subject common name (CN) of a verified mTLS client certificate to a user and role,
// so that a cluster whose clients hold certificates needs no bearer tokens (docs/operations.md "Client
// certificates as users"). Read from --cert-users FILE, one certificate a line:
//
//   # comment
//   <common name> <user> <role>        role: user | admin
//
// Rules checked on load, all at once, each named by file and line: three fields; a CN of 1-64 printable
// characters without spaces, not repeated; a user of 1-64 characters of [A-Za-z0-9._@-]; a role user or
// admin. Only a certificate that TLS verified against --tls-client-ca is looked up (the transports ask only
// then), and a bearer token, when a call carries one, decides instead.
//
// Thread safety: immutable after loading; find() may be called from any thread.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/caller.h"

namespace fsdyn::server {

class CertUserTable {
 public:
  // Parses the text; `source` names it in errors ("FILE:LINE: ..."). Appends every problem to *errors and
  // returns false when there is any.
  bool parse(std::string_view text, const std::string& source, std::vector<std::string>* errors);
  bool load_file(const std::string& path, std::vector<std::string>* errors);

  bool empty() const { return users_.empty(); }
  // The caller of a verified certificate whose subject CN is `common_name`, or nullopt.
  std::optional<Caller> find(std::string_view common_name) const;

 private:
  std::map<std::string, Caller, std::less<>> users_;  // CN -> caller
};

}  // namespace fsdyn::server
