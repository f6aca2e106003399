// Byte encodings of the values storage keeps in BLOB columns (docs/storage.md "Schema").
//
// Sample arrays are packed IEEE-754 float64, least significant byte first, with no header: a chunk's t and v
// columns each hold 8*n bytes for its n samples. String maps (labels are a table; error metadata is a column)
// are a sequence of (u32 length, bytes) pairs key, value, key, value, ... with little-endian lengths.
// Invariants: none. Thread safety: pure functions.
#pragma once

#include <bit>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fsdyn::storage::detail {

// Appends the little-endian bytes of values to out. On little-endian hosts this is a memcpy.
void pack_f64le(const double* values, size_t n, std::string* out);
// True when the host stores double in the packed layout, so a vector's bytes can be bound directly.
constexpr bool host_is_packed_f64le() { return std::endian::native == std::endian::little; }
// Decodes 8*n bytes into n doubles appended to out; false (out untouched) when bytes.size() is not 8*n.
bool unpack_f64le(std::string_view bytes, size_t n, std::vector<double>* out);

// Reserves room for n more doubles in *out. A large read (1 M samples = 8 MB per vector) is dominated by
// first-touch page faults of the fresh buffer, which are expensive under virtualization; on Linux the
// buffer's 2 MiB-aligned interior is asked for as transparent huge pages ("madvise" mode), turning ~2000
// faults per 8 MB into ~4. Advisory: a failure changes nothing.
void reserve_large(std::vector<double>* out, size_t n);

std::string encode_string_map(const std::map<std::string, std::string>& m);
// nullopt when the bytes are not a well-formed encoding.
std::optional<std::map<std::string, std::string>> decode_string_map(std::string_view bytes);

}  // namespace fsdyn::storage::detail
