#include "storage/codec.h"

#include <cstring>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace fsdyn::storage::detail {
namespace {

// Used only on big-endian hosts (if constexpr below): clang warns that it is not emitted on little-endian ones.
[[maybe_unused]] uint64_t byteswap64(uint64_t x) {
  x = ((x & 0x00000000ffffffffULL) << 32) | ((x & 0xffffffff00000000ULL) >> 32);
  x = ((x & 0x0000ffff0000ffffULL) << 16) | ((x & 0xffff0000ffff0000ULL) >> 16);
  return ((x & 0x00ff00ff00ff00ffULL) << 8) | ((x & 0xff00ff00ff00ff00ULL) >> 8);
}

void put_u32le(uint32_t v, std::string* out) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

bool get_u32le(std::string_view* in, uint32_t* v) {
  if (in->size() < 4) return false;
  *v = 0;
  for (int i = 0; i < 4; ++i) *v |= static_cast<uint32_t>(static_cast<unsigned char>((*in)[i])) << (8 * i);
  in->remove_prefix(4);
  return true;
}

}  // namespace

void reserve_large(std::vector<double>* out, size_t n) {
  out->reserve(out->size() + n);
#ifdef __linux__
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<uintptr_t>(out->data() + out->size());
  const auto end = reinterpret_cast<uintptr_t>(out->data() + out->capacity());
  const uintptr_t a = (begin + kHuge - 1) & ~(kHuge - 1), b = end & ~(kHuge - 1);
  if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
#endif
}

void pack_f64le(const double* values, size_t n, std::string* out) {
  size_t start = out->size();
  out->resize(start + 8 * n);
  char* dst = out->data() + start;
  if constexpr (host_is_packed_f64le()) {
    if (n) std::memcpy(dst, values, 8 * n);
  } else {
    for (size_t i = 0; i < n; ++i) {
      uint64_t bits = byteswap64(std::bit_cast<uint64_t>(values[i]));
      std::memcpy(dst + 8 * i, &bits, 8);
    }
  }
}

bool unpack_f64le(std::string_view bytes, size_t n, std::vector<double>* out) {
  if (bytes.size() != 8 * n) return false;
  if constexpr (host_is_packed_f64le()) {
    // Aligned source (SQLite's blob buffers come from malloc): append in one pass, without the zero fill of
    // resize() (which doubles the memory traffic on large reads).
    if (reinterpret_cast<uintptr_t>(bytes.data()) % alignof(double) == 0) {
      const auto* p = reinterpret_cast<const double*>(bytes.data());
      out->insert(out->end(), p, p + n);
      return true;
    }
  }
  size_t start = out->size();
  out->resize(start + n);
  double* dst = out->data() + start;
  if constexpr (host_is_packed_f64le()) {
    if (n) std::memcpy(dst, bytes.data(), 8 * n);
  } else {
    for (size_t i = 0; i < n; ++i) {
      uint64_t bits;
      std::memcpy(&bits, bytes.data() + 8 * i, 8);
      dst[i] = std::bit_cast<double>(byteswap64(bits));
    }
  }
  return true;
}

std::string encode_string_map(const std::map<std::string, std::string>& m) {
  std::string out;
  for (const auto& [k, v] : m) {
    put_u32le(static_cast<uint32_t>(k.size()), &out);
    out += k;
    put_u32le(static_cast<uint32_t>(v.size()), &out);
    out += v;
  }
  return out;
}

std::optional<std::map<std::string, std::string>> decode_string_map(std::string_view in) {
  std::map<std::string, std::string> m;
  while (!in.empty()) {
    uint32_t kn, vn;
    if (!get_u32le(&in, &kn) || in.size() < kn) return std::nullopt;
    std::string k(in.substr(0, kn));
    in.remove_prefix(kn);
    if (!get_u32le(&in, &vn) || in.size() < vn) return std::nullopt;
    m[std::move(k)] = std::string(in.substr(0, vn));
    in.remove_prefix(vn);
  }
  return m;
}

}  // namespace fsdyn::storage::detail
