#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "scx/core/config.h"
#include "scx/core/files.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/recording_view.h"
#include "scx/experiments/run_folder.h"
#include "scx/sim/world_loader.h"
#include "test_util.h"

using namespace scx;

namespace {

// Two seconds in a closed room with the oracle's completions, recorded.
const char* kRecordedRoom = R"(
seed: 2
world:
  seed: 5
  generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}
map:
  measured: {kind: tsdf, voxel_size: 0.08}
  view: {kind: hierarchical}
predictor: {kind: oracle}
planner:
  gain: {kind: sc}
  collision: {mode: conservative}
mission: {budget_s: 2, predict_rate: 1, eval_period: 1}
)";

experiments::Scenario recordedRoom() { return experiments::Scenario::fromYaml(YAML::Load(kRecordedRoom)); }

std::vector<uint8_t> gunzip(const std::string& path) {
  const std::vector<uint8_t> in = core::readFileBytes(path);
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, 15 + 16), Z_OK);
  std::vector<uint8_t> out;
  uint8_t chunk[65536];
  z.next_in = const_cast<Bytef*>(in.data());
  z.avail_in = static_cast<uInt>(in.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = chunk;
    z.avail_out = sizeof(chunk);
    rc = inflate(&z, Z_NO_FLUSH);
    out.insert(out.end(), chunk, chunk + (sizeof(chunk) - z.avail_out));
  }
  inflateEnd(&z);
  EXPECT_EQ(rc, Z_STREAM_END) << path;
  return out;
}

// Little-endian fields read in order.
struct Reader {
  const std::vector<uint8_t>& bytes;
  size_t at = 0;
  template <class T>
  T get() {
    T v;
    EXPECT_LE(at + sizeof(T), bytes.size());
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string magic() {
    at += 8;
    return std::string(bytes.begin() + static_cast<long>(at) - 8, bytes.begin() + static_cast<long>(at));
  }
};

}  // namespace

TEST(RecordingView, ReplaysARecordingIntoARunFolderWithItsFramesAndCompletions) {
  const std::string file = test::tempPath("room.screc");
  const auto recorded = experiments::Mission(recordedRoom(), file).run();
  const std::string folder = experiments::recordingViewFolder(file);
  EXPECT_EQ(folder, file + ".view");
  EXPECT_TRUE(experiments::runFinished(folder));
  for (const char* name : {"summary.json", "trajectory.csv", "viewer_sc.bin.gz", "sc_voxels.ply"})
    EXPECT_TRUE(std::filesystem::exists(folder + "/" + name)) << name;
  EXPECT_FALSE(std::filesystem::exists(folder + "/viewer_planner.bin.gz"));  // a replay flies no planner

  const learning::Recording recording = learning::Recording::load(file);
  ASSERT_EQ(recording.frameCount(), recorded.frames);

  // Frames: every frame's depth at a byte per pixel, within half a step of the rendered depth.
  const std::vector<uint8_t> frames = gunzip(folder + "/viewer_frames.bin.gz");
  Reader f{frames};
  EXPECT_EQ(f.magic(), "SCXVFRM1");
  ASSERT_EQ(f.get<uint32_t>(), recording.frameCount());
  const auto scenario = recordedRoom();
  const uint32_t width = f.get<uint32_t>(), height = f.get<uint32_t>();
  EXPECT_EQ(width, static_cast<uint32_t>(scenario.camera.width));
  EXPECT_EQ(height, static_cast<uint32_t>(scenario.camera.height));
  const float range = f.get<float>();
  EXPECT_EQ(range, static_cast<float>(scenario.camera.max_range));
  for (size_t i = 0; i < recording.frameCount(); ++i) EXPECT_EQ(f.get<double>(), recording.frame(i).time);
  const sim::World world = sim::loadWorld(scenario.world);
  const sim::RayScene scene(world);
  const sim::DepthCamera camera(scene, scenario.camera);
  size_t returns = 0;
  for (size_t i = 0; i < recording.frameCount(); ++i) {
    const core::DepthFrame depth = recording.depthFrame(i, &camera);
    for (size_t p = 0; p < depth.depth.size(); ++p) {
      const uint8_t v = f.get<uint8_t>();
      if (depth.depth[p] <= 0.0f) {
        EXPECT_EQ(v, 0);
        continue;
      }
      ++returns;
      EXPECT_GE(v, 1);
      EXPECT_LE(std::abs(v * range / 255.0 - depth.depth[p]), 0.5 * range / 255.0 + 1e-6) << "frame " << i;
    }
  }
  EXPECT_EQ(f.at, frames.size());
  EXPECT_GT(returns, 1000u);

  // Completions: the occupied voxels (a class other than empty) of every recorded one, in voxel order.
  const std::vector<uint8_t> completions = gunzip(folder + "/viewer_completions.bin.gz");
  Reader c{completions};
  EXPECT_EQ(c.magic(), "SCXVCMP1");
  ASSERT_EQ(c.get<uint32_t>(), recording.predictionCount());
  ASSERT_GT(recording.predictionCount(), 1u);
  size_t occupied_total = 0;
  for (size_t i = 0; i < recording.predictionCount(); ++i) {
    const core::ScPrediction p = recording.prediction(i);
    EXPECT_EQ(c.get<double>(), p.time);
    EXPECT_EQ(c.get<double>(), p.voxel_size);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(c.get<int32_t>(), p.origin[a]);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(c.get<int32_t>(), p.dims[a]);
    std::vector<uint8_t> bits((p.voxelCount() + 7) / 8);
    for (auto& b : bits) b = c.get<uint8_t>();
    std::vector<uint8_t> expected;
    for (size_t v = 0; v < p.voxelCount(); ++v) {
      const bool occupied = p.valid[v] && p.argmax(v) != 0;
      EXPECT_EQ(((bits[v / 8] >> (v % 8)) & 1) != 0, occupied) << "voxel " << v;
      if (occupied) expected.push_back(static_cast<uint8_t>(p.argmax(v)));
    }
    ASSERT_EQ(c.get<uint32_t>(), expected.size());
    for (const uint8_t label : expected) EXPECT_EQ(c.get<uint8_t>(), label);
    occupied_total += expected.size();
  }
  EXPECT_EQ(c.at, completions.size());
  EXPECT_GT(occupied_total, 0u);
}

TEST(RecordingView, ReusesAFinishedFolderAndRebuildsAStaleOne) {
  const std::string file = test::tempPath("reused.screc");
  experiments::Mission(recordedRoom(), file).run();
  const std::string folder = experiments::recordingViewFolder(file);
  const std::string marker = folder + "/" + experiments::kCompletionMarker;
  const auto first = std::filesystem::last_write_time(marker);
  experiments::recordingViewFolder(file);
  EXPECT_EQ(std::filesystem::last_write_time(marker), first);  // not converted again
  // A newer recording (the run recorded again) is converted again.
  std::filesystem::last_write_time(file, first + std::chrono::seconds(5));
  experiments::recordingViewFolder(file);
  const auto second = std::filesystem::last_write_time(marker);
  EXPECT_GT(second, first);
  // A malformed marker (an interrupted or foreign folder) too.
  std::filesystem::last_write_time(file, first);  // older than the marker: only the marker decides
  core::writeTextAtomic(marker, "{}\n");
  experiments::recordingViewFolder(file);
  EXPECT_NO_THROW(experiments::finishedRunSettings(folder));
}

TEST(RecordingView, RefusesAFileThatIsNoRecording) {
  const std::string file = test::tempPath("not_a_recording.screc");
  core::writeTextAtomic(file, "hello\n");
  EXPECT_NE(test::errorOf([&] { experiments::recordingViewFolder(file); }).find("not_a_recording.screc"),
            std::string::npos);
}
