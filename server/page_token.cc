#include "server/page_token.h"

#include <cstdio>
#include <functional>

namespace fsdyn::server {

namespace {
uint64_t key_hash(const std::string& key) {
  // FNV-1a: stable across processes (std::hash is not guaranteed to be).
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  return h;
}
}  // namespace

std::string encode_page_token(const std::string& query_key, int64_t offset) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "p1.%llx.%016llx", static_cast<unsigned long long>(offset),
                static_cast<unsigned long long>(key_hash(query_key) ^ (static_cast<uint64_t>(offset) * 0x9e3779b97f4a7c15ull)));
  return buf;
}

bool decode_page_token(const std::string& token, const std::string& query_key, int64_t* offset) {
  unsigned long long off = 0, check = 0;
  int consumed = 0;
  if (std::sscanf(token.c_str(), "p1.%llx.%16llx%n", &off, &check, &consumed) != 2) return false;
  if (static_cast<size_t>(consumed) != token.size()) return false;
  if (check != (key_hash(query_key) ^ (static_cast<uint64_t>(off) * 0x9e3779b97f4a7c15ull))) return false;
  *offset = static_cast<int64_t>(off);
  return true;
}

}  // namespace fsdyn::server
