#include "server/http_compression.h"

#include <httplib.h>

#include <sstream>
#include <string>

namespace fsdyn::server {

void drop_brotli_from_accept_encoding(const httplib::Request& req) {
  auto it = req.headers.find("Accept-Encoding");
  if (it == req.headers.end() || it->second.find("br") == std::string::npos) return;
  std::string kept;
  std::stringstream in(it->second);
  for (std::string part; std::getline(in, part, ',');) {
    const auto b = part.find_first_not_of(' ');
    if (b == std::string::npos || part.compare(b, 2, "br") == 0) continue;
    kept += (kept.empty() ? "" : ", ") + part.substr(b);
  }
  // The Request is the server's own mutable object, handed to handlers as const; httplib reads this header
  // again when it writes the response, which is the point.
  const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");
  if (!kept.empty()) const_cast<httplib::Request&>(req).headers.emplace("Accept-Encoding", kept);
}

}  // namespace fsdyn::server
