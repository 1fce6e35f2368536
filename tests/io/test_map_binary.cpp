#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <sstream>

#include "map_test_util.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"

using namespace mlei;
using mlei::io::testing::bit_identical;
using mlei::io::testing::sample_archive;

namespace {

std::string to_binary(const qd::GridArchive& a) {
  std::ostringstream out;
  io::write_map_binary(out, a);
  return out.str();
}

qd::GridArchive from_binary(const std::string& bytes, const io::MapReadOptions& o = {}) {
  std::istringstream in(bytes);
  return io::read_map_binary(in, "m.bin", o);
}

std::uint32_t le32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

void put_le32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

void put_le64(std::string& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

/// Recomputes the trailing CRC so that a test reaches the check after the checksum.
void reseal(std::string& b) {
  std::size_t n = b.size() - 4;
  put_le32(b, n, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(b.data()), n)));
}

std::string error_of(const std::string& bytes, const io::MapReadOptions& o = {}) {
  try {
    from_binary(bytes, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(MapBinary, RoundTripsBitIdentical) {
  for (auto binning : {qd::Binning::kFloor, qd::Binning::kRound}) {
    qd::GridArchive a = sample_archive(3, 4, 5, binning, 7);
    std::string bytes = to_binary(a);
    qd::GridArchive b = from_binary(bytes);
    EXPECT_TRUE(bit_identical(a, b));
    EXPECT_EQ(b.shape().binning, binning);
    EXPECT_EQ(to_binary(b), bytes);
  }
}

TEST(MapBinary, EmptyArchiveRoundTrips) {
  qd::GridArchive a(qd::CellLayout::uniform(2, 3), 4);
  qd::GridArchive b = from_binary(to_binary(a));
  EXPECT_TRUE(b == a);
  EXPECT_EQ(b.size(), 0u);
}

TEST(MapBinary, LayoutIsLittleEndianAsDocumented) {
  // A hand-built 1-D map: 2 bins over [0, 1], floor, genome 1, one elite in cell 1.
  qd::GridArchive a(qd::CellLayout::uniform(1, 2), 1);
  a.insert(Vector::Constant(1, 0.75), 2.0, Vector::Constant(1, 0.5));
  std::string b = to_binary(a);
  ASSERT_EQ(b.size(), 32u + 20u + (8u + 8u * 3u) + 4u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89MLEIMAP", 8));
  EXPECT_EQ(le32(b, 8), 1u);   // version
  EXPECT_EQ(le32(b, 12), 1u);  // dims
  EXPECT_EQ(le32(b, 16), 0u);  // floor
  EXPECT_EQ(le32(b, 20), 1u);  // genome size
  EXPECT_EQ(le32(b, 24), 1u);  // elites, low word
  EXPECT_EQ(le32(b, 28), 0u);  // elites, high word
  EXPECT_EQ(le32(b, 32), 2u);  // bins
  // upper = 1.0 = 0x3FF0000000000000, little-endian: 00 .. 00 F0 3F
  EXPECT_EQ(static_cast<unsigned char>(b[44 + 6]), 0xF0);
  EXPECT_EQ(static_cast<unsigned char>(b[44 + 7]), 0x3F);
  EXPECT_EQ(le32(b, 52), 1u);  // the elite's cell
  // reward 2.0 = 0x4000000000000000 at 52 + 8 + 8
  EXPECT_EQ(static_cast<unsigned char>(b[68 + 7]), 0x40);
  // The checksum is zlib's CRC-32 of everything before it.
  std::size_t n = b.size() - 4;
  EXPECT_EQ(le32(b, n), static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(b.data()), n)));
}

TEST(MapBinary, EmptyInputIsAnError) { EXPECT_NE(error_of("").find("m.bin: empty file"), std::string::npos); }

TEST(MapBinary, WrongMagicIsAnError) {
  std::string b = to_binary(sample_archive(2, 3, 2, qd::Binning::kFloor, 1));
  b[1] = 'X';
  EXPECT_NE(error_of(b).find("m.bin: byte 0: not an mlei binary map"), std::string::npos);
}

TEST(MapBinary, WrongVersionIsAnError) {
  std::string b = to_binary(sample_archive(2, 3, 2, qd::Binning::kFloor, 1));
  put_le32(b, 8, 3);
  EXPECT_NE(error_of(b).find("byte 8: unsupported format version 3"), std::string::npos);
  // Version 2 is a CVT, whose binning field must say so.
  put_le32(b, 8, 2);
  EXPECT_NE(error_of(b).find("byte 16: binning code 0 in a version 2 (CVT) map"), std::string::npos);
}

TEST(MapBinary, EveryTruncationIsAnError) {
  std::string b = to_binary(sample_archive(2, 3, 2, qd::Binning::kRound, 3));
  for (std::size_t n = 1; n < b.size(); ++n) {
    std::string e = error_of(b.substr(0, n));
    EXPECT_NE(e.find("m.bin: byte"), std::string::npos) << n << ": " << e;
  }
  EXPECT_NE(error_of(b.substr(0, b.size() - 1)).find("truncated"), std::string::npos);
}

TEST(MapBinary, TrailingBytesAreAnError) {
  std::string b = to_binary(sample_archive(2, 3, 2, qd::Binning::kRound, 3)) + "x";
  EXPECT_NE(error_of(b).find("unexpected data after the checksum"), std::string::npos);
}

TEST(MapBinary, EveryFlippedBitIsDetected) {
  std::string good = to_binary(sample_archive(2, 2, 1, qd::Binning::kFloor, 5, 6));
  for (std::size_t i = 0; i < good.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string b = good;
      b[i] = static_cast<char>(b[i] ^ (1 << bit));
      EXPECT_NE(error_of(b), "(no error)") << "byte " << i << " bit " << bit;
    }
}

TEST(MapBinary, BadChecksumNamesItsOffset) {
  std::string b = to_binary(sample_archive(2, 3, 2, qd::Binning::kFloor, 1));
  b[60] = static_cast<char>(b[60] ^ 0x10);  // inside the first elite
  EXPECT_NE(error_of(b).find("byte " + std::to_string(b.size() - 4) + ": checksum mismatch"), std::string::npos);
}

TEST(MapBinary, AbsurdSizesAreRefusedBeforeAllocating) {
  std::string b = to_binary(sample_archive(2, 3, 2, qd::Binning::kFloor, 1));
  std::string huge_bins = b;
  put_le32(huge_bins, 32, 0xffffffffu);
  put_le32(huge_bins, 36, 0xffffffffu);
  reseal(huge_bins);
  EXPECT_NE(error_of(huge_bins).find("refusing to allocate"), std::string::npos);

  std::string huge_genome = b;
  put_le32(huge_genome, 20, 0xffffffffu);
  reseal(huge_genome);
  EXPECT_NE(error_of(huge_genome).find("byte 20: genome size"), std::string::npos);

  std::string huge_dims = b;
  put_le32(huge_dims, 12, 1000000);
  EXPECT_NE(error_of(huge_dims).find("byte 12: descriptor dimension"), std::string::npos);

  std::string huge_count = b;
  put_le64(huge_count, 24, 0xffffffffffffull);
  reseal(huge_count);
  EXPECT_NE(error_of(huge_count).find("byte 24:"), std::string::npos);

  io::MapReadOptions small;
  small.max_cells = 8;  // the 3x3 grid has 9
  EXPECT_NE(error_of(b, small).find("more than 8 cells"), std::string::npos);
}

TEST(MapBinary, NanAndInconsistentElitesAreErrors) {
  qd::GridArchive a(qd::CellLayout::uniform(1, 2), 1);
  a.insert(Vector::Constant(1, 0.75), 2.0, Vector::Constant(1, 0.5));
  std::string good = to_binary(a);
  std::string nan_reward = good;
  put_le64(nan_reward, 68, 0x7ff8000000000000ull);
  reseal(nan_reward);
  EXPECT_NE(error_of(nan_reward).find("byte 68: elite 0: reward is not finite"), std::string::npos);

  std::string wrong_cell = good;
  put_le64(wrong_cell, 52, 0);
  reseal(wrong_cell);
  EXPECT_NE(error_of(wrong_cell).find("not in the stored cell 0"), std::string::npos);

  std::string outside = good;
  put_le64(outside, 52, 7);
  reseal(outside);
  EXPECT_NE(error_of(outside).find("cell 7 is outside the map of 2 cells"), std::string::npos);

  std::string bad_range = good;
  put_le64(bad_range, 44, 0);  // upper = 0 = lower
  reseal(bad_range);
  EXPECT_NE(error_of(bad_range).find("range of dimension 0 is empty"), std::string::npos);
}
