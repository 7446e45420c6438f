#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "scx/core/binary_io.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/ground_truth_grid.h"
#include "test_util.h"

using namespace scx::core;

TEST(BinaryIo, RoundTripAndDamageIsRefused) {
  const std::string path = scx::test::tempPath("bin_roundtrip.bin");
  BinaryWriter w("SCXTEST1", 3);
  w.write<int32_t>(-5);
  w.writeVector(std::vector<float>{1.f, 2.f});
  w.writeString("hello");
  w.save(path);

  BinaryReader r(path, "SCXTEST1", 3);
  EXPECT_EQ(r.read<int32_t>(), -5);
  EXPECT_EQ(r.readVector<float>(), (std::vector<float>{1.f, 2.f}));
  EXPECT_EQ(r.readString(), "hello");
  r.expectEnd();

  EXPECT_THROW(BinaryReader(path, "SCXOTHER", 3), scx::Error);
  EXPECT_THROW(BinaryReader(path, "SCXTEST1", 4), scx::Error);

  auto bytes = readFileBytes(path);
  auto truncated = bytes;
  truncated.resize(bytes.size() - 3);
  writeFileAtomic(path, truncated.data(), truncated.size());
  EXPECT_THROW(BinaryReader(path, "SCXTEST1", 3), scx::Error);

  bytes[14] ^= 0x40;
  writeFileAtomic(path, bytes.data(), bytes.size());
  try {
    BinaryReader(path, "SCXTEST1", 3);
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos);
  }
  writeFileAtomic(path, "", 0);
  EXPECT_THROW(BinaryReader(path, "SCXTEST1", 3), scx::Error);
}

TEST(BinaryIo, EmptyAndOverlongVectors) {
  // Found by fuzz_model_file: an empty vector passed its null data() to memcpy (UBSan), and a length
  // near 2^64 wrapped the size check (length * element size) and reached the allocation.
  const std::string path = scx::test::tempPath("bin_vectors.bin");
  BinaryWriter w("SCXTEST1", 3);
  w.writeVector(std::vector<int32_t>{});
  w.write<uint64_t>((uint64_t{1} << 62) + 1);  // times 4 bytes wraps to 4
  w.write<int32_t>(7);
  w.save(path);
  BinaryReader r(path, "SCXTEST1", 3);
  EXPECT_TRUE(r.readVector<int32_t>().empty());
  try {
    r.readVector<int32_t>();
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": vector length exceeds the file");
  }
}

TEST(GroundTruthGrid, SaveLoadRoundTrip) {
  GroundTruthGrid g(0.1, VoxelIndex(-2, -2, -1), Eigen::Vector3i(6, 5, 4));
  g.setLabel(VoxelIndex(0, 0, 0), 3);
  g.computeObservable(Eigen::Vector3d(0.25, 0.25, 0.15));
  const std::string path = scx::test::tempPath("gt.bin");
  g.save(path);
  EXPECT_TRUE(GroundTruthGrid::load(path) == g);
}
