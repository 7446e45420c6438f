// Map files: every layer round-trips exactly, and every kind of damaged or mismatched file is refused
// with an error that names the file and the problem.
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "analytic_scene.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/maps/layer_file.h"
#include "scx/maps/measured_layer_registry.h"
#include "test_util.h"

using namespace scx;
using namespace scx::maps;

using scx::test::errorOf;

namespace {

constexpr double kVoxel = 0.08;

core::DepthFrame frame(int yaw_step) {
  const test::AnalyticScene scene = test::boxesAndSpheres();
  const auto k = core::CameraIntrinsics::fromHorizontalFov(64, 48, M_PI / 2, 5.0);
  return scene.render(core::cameraPose(Eigen::Vector3d(3.4, 2.9, 1.6), yaw_step * M_PI / 2), k);
}

std::unique_ptr<MeasuredLayer> integrated(const std::string& kind) {
  MeasuredLayerOptions options;
  options.kind = kind;
  auto layer = makeMeasuredLayer(options);
  for (int i = 0; i < 2; ++i) layer->integrate(frame(i));
  return layer;
}

// The message of the scx::Error thrown by f, or "" when none is thrown.
void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  core::writeFileAtomic(path, bytes.data(), bytes.size());
}

}  // namespace

TEST(LayerFile, TsdfRoundTripsExactly) {
  const auto original = integrated("tsdf");
  const std::string path = test::tempPath("tsdf.map");
  original->save(path);
  const auto loaded = loadMeasuredLayer(path, MeasuredLayerOptions());
  ASSERT_EQ(loaded->kind(), "tsdf");
  const auto& a = dynamic_cast<const TsdfLayer&>(*original);
  const auto& b = dynamic_cast<const TsdfLayer&>(*loaded);
  ASSERT_EQ(a.tsdf().sortedBlockIndices(), b.tsdf().sortedBlockIndices());
  for (const auto& [index, block] : a.tsdf().blocks())
    EXPECT_EQ(0, std::memcmp(&block->voxel(0), &b.tsdf().block(index)->voxel(0), sizeof(TsdfVoxel) * kBlockVoxels));
  // The ESDF is derived, rebuilt on loading: the same as the one updated frame by frame.
  for (const auto& [index, block] : a.esdf().layer().blocks())
    EXPECT_EQ(
        0, std::memcmp(&block->voxel(0), &b.esdf().layer().block(index)->voxel(0), sizeof(EsdfVoxel) * kBlockVoxels));
  // Saving again gives the same bytes, and no temporary file is left behind.
  const std::string again = test::tempPath("tsdf_again.map");
  loaded->save(again);
  EXPECT_EQ(core::readFileBytes(path), core::readFileBytes(again));
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(LayerFile, OctomapRoundTripsExactly) {
  const auto original = integrated("octomap");
  const std::string path = test::tempPath("octomap.map");
  original->save(path);
  const auto loaded = loadMeasuredLayer(path, MeasuredLayerOptions());
  ASSERT_EQ(loaded->kind(), "octomap");
  const auto& a = dynamic_cast<const OctomapLayer&>(*original);
  const auto& b = dynamic_cast<const OctomapLayer&>(*loaded);
  size_t known = 0;
  for (int z = 0; z < 38; z += 2)
    for (int y = 0; y < 63; y += 2)
      for (int x = 0; x < 75; x += 2) {
        const core::VoxelIndex v(x, y, z);
        double pa = -1.0, pb = -1.0;
        ASSERT_EQ(a.probability(v, pa), b.probability(v, pb));
        EXPECT_EQ(pa, pb);
        known += pa >= 0.0;
      }
  EXPECT_GT(known, 1000u);
  const std::string again = test::tempPath("octomap_again.map");
  loaded->save(again);
  EXPECT_EQ(core::readFileBytes(path), core::readFileBytes(again));
}

TEST(LayerFile, DamagedFilesAreRefused) {
  const std::string good = test::tempPath("good.map");
  integrated("tsdf")->save(good);
  const auto bytes = core::readFileBytes(good);
  const std::string bad = test::tempPath("bad.map");
  const MeasuredLayerOptions options;
  const auto load = [&] { loadMeasuredLayer(bad, options); };

  auto truncated = bytes;
  truncated.resize(bytes.size() / 2);
  writeBytes(bad, truncated);
  EXPECT_NE(errorOf(load).find("checksum mismatch"), std::string::npos) << errorOf(load);
  truncated.resize(10);
  writeBytes(bad, truncated);
  EXPECT_NE(errorOf(load).find("truncated"), std::string::npos) << errorOf(load);

  auto flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x01;
  writeBytes(bad, flipped);
  EXPECT_NE(errorOf(load).find("checksum mismatch"), std::string::npos) << errorOf(load);

  auto foreign = bytes;
  foreign[0] = 'X';
  writeBytes(bad, foreign);
  EXPECT_NE(errorOf(load).find("wrong magic"), std::string::npos) << errorOf(load);

  writeBytes(bad, {});
  EXPECT_NE(errorOf(load).find("empty"), std::string::npos) << errorOf(load);

  EXPECT_NE(errorOf([&] { loadMeasuredLayer(test::tempPath("missing.map"), options); }).find("missing.map"),
            std::string::npos);
  // Every message names the file.
  EXPECT_EQ(errorOf(load).rfind(bad, 0), 0u) << errorOf(load);
}

TEST(LayerFile, MismatchedFilesAreRefused) {
  const auto tsdf = integrated("tsdf");
  const std::string tsdf_path = test::tempPath("mismatch_tsdf.map");
  tsdf->save(tsdf_path);

  MeasuredLayerOptions coarse;
  coarse.voxel_size = 0.1;
  EXPECT_NE(errorOf([&] { loadMeasuredLayer(tsdf_path, coarse); }).find("voxel size 0.080000 m, expected 0.100000 m"),
            std::string::npos);

  // Another voxel type: the ESDF layer written as a map file, read as a TSDF.
  const std::string esdf_path = test::tempPath("mismatch_esdf.map");
  writeLayerFile(dynamic_cast<const TsdfLayer&>(*tsdf).esdf().layer(), esdf_path, "esdf");
  EXPECT_NE(errorOf([&] {
              TsdfLayer::load(esdf_path, kVoxel, TsdfLayerOptions());
            }).find("voxel type 'esdf', expected 'tsdf'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadMeasuredLayer(esdf_path, MeasuredLayerOptions()); }).find("is no measured layer"),
            std::string::npos);

  // An OctoMap file read as a TSDF, and a TSDF file read as an OctoMap.
  const std::string octo_path = test::tempPath("mismatch_octo.map");
  integrated("octomap")->save(octo_path);
  EXPECT_NE(errorOf([&] {
              TsdfLayer::load(octo_path, kVoxel, TsdfLayerOptions());
            }).find("voxel type 'octomap', expected 'tsdf'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              OctomapLayer::load(tsdf_path, kVoxel, OctomapLayerOptions());
            }).find("voxel type 'tsdf', expected 'octomap'"),
            std::string::npos);

  // Voxels of another size under the right name (a changed struct), and another block size.
  struct Wide {
    float distance, weight, extra;
  };
  Layer<Wide> wide(kVoxel);
  wide.allocateBlock(core::BlockIndex::Zero());
  const std::string wide_path = test::tempPath("mismatch_wide.map");
  writeLayerFile(wide, wide_path, "tsdf");
  EXPECT_NE(
      errorOf([&] { TsdfLayer::load(wide_path, kVoxel, TsdfLayerOptions()); }).find("voxels of 12 bytes, expected 8"),
      std::string::npos);
  core::BinaryWriter w = beginMapFile({kVoxel, 8, "tsdf", sizeof(TsdfVoxel)});
  w.write<uint64_t>(0);
  const std::string block_path = test::tempPath("mismatch_block.map");
  w.save(block_path);
  EXPECT_NE(errorOf([&] { TsdfLayer::load(block_path, kVoxel, TsdfLayerOptions()); }).find("block size 8, expected 16"),
            std::string::npos);
}

TEST(LayerFile, ExtremeBlockIndicesAreRefused) {
  // It loaded, and the ESDF overflowed int32 on its voxel indices (UBSan).
  const std::string path = test::tempPath("extreme.map");
  for (int32_t index : {INT32_MAX, INT32_MIN, kMaxFileBlockIndex + 1}) {
    core::BinaryWriter w = beginMapFile({kVoxel, kBlockSize, TsdfLayer::kVoxelType, sizeof(TsdfVoxel)});
    w.write<uint64_t>(1);
    for (int32_t i : {0, index, 0}) w.write(i);
    w.append(std::vector<uint8_t>(sizeof(TsdfVoxel) * kBlockVoxels).data(), sizeof(TsdfVoxel) * kBlockVoxels);
    w.save(path);
    EXPECT_EQ(errorOf([&] { loadMeasuredLayer(path, MeasuredLayerOptions{}); }),
              path + ": block index " + std::to_string(index) + " beyond +-1048576");
  }
}
