// Byte layouts of the stored blobs (storage/codec.h). Reference: IEEE 754-2008 binary64 encodings, written
// least significant byte first (1.0 = 0x3FF0000000000000, -2.5 = 0xC004000000000000).
#include "storage/codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fsdyn::storage::detail {
namespace {

TEST(Codec, PacksFloat64LittleEndianBytes) {
  const double values[] = {1.0, -2.5};
  std::string bytes;
  pack_f64le(values, 2, &bytes);
  const unsigned char expected[] = {0, 0, 0, 0, 0, 0, 0xF0, 0x3F, 0, 0, 0, 0, 0, 0, 0x04, 0xC0};
  ASSERT_EQ(bytes.size(), sizeof(expected));
  for (size_t i = 0; i < sizeof(expected); ++i) EXPECT_EQ(static_cast<unsigned char>(bytes[i]), expected[i]) << i;
}

TEST(Codec, RoundTripIsBitExactIncludingSpecialValues) {
  const std::vector<double> in = {0.0, -0.0, 1e-310, std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::infinity(), std::nan(""), 3.141592653589793};
  std::string bytes;
  pack_f64le(in.data(), in.size(), &bytes);
  std::vector<double> out;
  ASSERT_TRUE(unpack_f64le(bytes, in.size(), &out));
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(std::bit_cast<uint64_t>(out[i]), std::bit_cast<uint64_t>(in[i])) << i;
  }
}

TEST(Codec, UnpackRefusesWrongLength) {
  std::vector<double> out = {7.0};
  EXPECT_FALSE(unpack_f64le(std::string(15, '\0'), 2, &out));
  EXPECT_EQ(out.size(), 1u);  // untouched
}

TEST(Codec, StringMapRoundTripAndMalformedInput) {
  std::map<std::string, std::string> m = {{"step", "120"}, {"time", "0.25"}, {"", std::string("a\0b", 3)}};
  std::string enc = encode_string_map(m);
  auto dec = decode_string_map(enc);
  ASSERT_TRUE(dec);
  EXPECT_EQ(*dec, m);
  EXPECT_FALSE(decode_string_map(enc.substr(0, enc.size() - 1)));
  EXPECT_TRUE(decode_string_map("")->empty());
}

}  // namespace
}  // namespace fsdyn::storage::detail
