#include "server/page_token.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace fsdyn::server {

namespace {
uint64_t key_hash(const std::string& key) {
  // FNV-1a: stable across processes (std::hash is not guaranteed to be).
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) out.append(1, digits[c >> 4]).append(1, digits[c & 15]);
  return out;
}

bool unhex(const std::string& text, std::string* out) {
  if (text.size() % 2) return false;
  out->clear();
  for (size_t i = 0; i < text.size(); i += 2) {
    char pair[3] = {text[i], text[i + 1], 0};
    char* end = nullptr;
    const long v = std::strtol(pair, &end, 16);
    if (*end != '\0' || !std::isxdigit(static_cast<unsigned char>(pair[0]))) return false;
    out->push_back(static_cast<char>(v));
  }
  return true;
}

// "p2.<priority>.<create_time>.<hex id>": the part the check covers.
std::string payload(const storage::RunCursor& c) {
  return "p2." + std::to_string(c.priority) + "." + std::to_string(c.create_time) + "." + hex(c.id);
}

std::string check_of(const std::string& query_key, const std::string& body) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(key_hash(query_key + "\x1f" + body)));
  return buf;
}
}  // namespace

std::string encode_page_token(const std::string& query_key, const storage::RunCursor& after) {
  const std::string body = payload(after);
  return body + "." + check_of(query_key, body);
}

bool decode_page_token(const std::string& token, const std::string& query_key, storage::RunCursor* after) {
  const auto last_dot = token.rfind('.');
  if (token.rfind("p2.", 0) != 0 || last_dot == std::string::npos || last_dot < 3) return false;
  const std::string body = token.substr(0, last_dot);
  if (token.substr(last_dot + 1) != check_of(query_key, body)) return false;
  long long priority = 0, create_time = 0;
  int consumed = 0;
  if (std::sscanf(body.c_str(), "p2.%lld.%lld.%n", &priority, &create_time, &consumed) != 2 || consumed <= 0) return false;
  storage::RunCursor c;
  c.priority = static_cast<int>(priority);
  c.create_time = create_time;
  if (!unhex(body.substr(static_cast<size_t>(consumed)), &c.id) || c.id.empty()) return false;
  if (payload(c) != body) return false;  // one spelling per cursor: no leading zeros, signs or spaces
  *after = std::move(c);
  return true;
}

}  // namespace fsdyn::server
