// Recordings: a run's frames and predictions written, read back and replayed bit for bit, with the
// depth re-rendered from the world (noise included) or stored on request.
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>

#include "scx/core/binary_io.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/pose.h"
#include "scx/core/rng.h"
#include "scx/learning/oracle_predictor.h"
#include "scx/learning/recording.h"
#include "scx/learning/replay_predictor.h"
#include "scx/maps/fusion_strategy.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_generator.h"
#include "test_util.h"

using scx::core::ScPrediction;

namespace {

// A network-like predictor: softmax-like random class probabilities over the oracle's mask.
class NoisyPredictor : public scx::learning::ScPredictor {
 public:
  NoisyPredictor(scx::learning::ScPredictor& mask, uint64_t seed) : mask_(mask), rng_(seed) {}
  std::string kind() const override { return "noisy"; }
  ScPrediction predict(const scx::core::DepthFrame& frame) override {
    ScPrediction p = mask_.predict(frame);
    for (size_t i = 0; i < p.voxelCount(); ++i) {
      float sum = 0.0f;
      float* c = p.classProbs(i);
      for (int k = 0; k < scx::core::kNumClasses; ++k) sum += (c[k] = static_cast<float>(rng_.uniform()) + 4.0f * c[k]);
      for (int k = 0; k < scx::core::kNumClasses; ++k) c[k] /= sum;
    }
    return p;
  }

 private:
  scx::learning::ScPredictor& mask_;
  scx::core::Rng rng_;
};

struct Run {
  scx::sim::World world = scx::sim::generateWorld([] {
    scx::sim::GeneratorOptions o;
    o.seed = 11;
    o.size = {8.0, 6.0};
    o.min_rooms = 2;
    o.max_rooms = 3;
    return o;
  }());
  scx::core::GroundTruthGrid gt = scx::sim::buildGroundTruth(world, 0.08);
  scx::sim::RayScene scene{world};
  scx::sim::DepthCameraOptions camera_options = [] {
    scx::sim::DepthCameraOptions o;
    o.noise.enabled = true;
    return o;
  }();
  scx::sim::DepthCamera camera{scene, camera_options};
};

const Run& run() {
  static const Run r;
  return r;
}

// Records a short run: 6 frames turning on the spot, a prediction every second frame.
scx::learning::Recording record(scx::learning::ScPredictor& predictor, bool depth_stored,
                                std::vector<scx::core::DepthFrame>* frames, std::vector<ScPrediction>* predictions) {
  scx::learning::RecordingHeader header;
  header.predictor = predictor.kind();
  header.bypass_fusion = predictor.bypassesFusion();
  header.seed = 5;
  header.scenario = "world: {seed: 11}\n";
  header.depth_stored = depth_stored;
  scx::learning::Recording recording(header);
  scx::core::Rng rng(header.seed);
  for (int k = 0; k < 6; ++k) {
    const auto T_W_C = scx::core::cameraPose(run().world.start, 0.7 * k, 0.1);
    const uint64_t noise_seed = rng.next();
    const auto frame = scx::learning::renderFrame(run().camera, T_W_C, 0.5 * k, noise_seed);
    recording.addFrame(frame, noise_seed);
    frames->push_back(frame);
    if (k % 2 == 0) {
      predictions->push_back(predictor.predict(frame));
      recording.addPrediction(predictions->back());
    }
  }
  return recording;
}

}  // namespace

void expectSamePrediction(const ScPrediction& replayed, const ScPrediction& original) {
  EXPECT_EQ(replayed.time, original.time);
  EXPECT_EQ(std::memcmp(replayed.T_W_C.data(), original.T_W_C.data(), 16 * sizeof(double)), 0);
  EXPECT_EQ(replayed.voxel_size, original.voxel_size);
  EXPECT_EQ(replayed.origin, original.origin);
  EXPECT_EQ(replayed.dims, original.dims);
  ASSERT_EQ(replayed.valid, original.valid);
  for (size_t i = 0; i < original.voxelCount(); ++i) {
    if (!original.valid[i]) continue;
    ASSERT_EQ(replayed.argmax(i), original.argmax(i)) << i;
    const float a = replayed.occupancy(i), b = original.occupancy(i);
    ASSERT_EQ(std::memcmp(&a, &b, sizeof(float)), 0) << i;
  }
}

// The SC layer's voxels, in block order, as bytes.
std::vector<uint8_t> layerBytes(const scx::maps::ScLayer& layer) {
  std::vector<uint8_t> out;
  for (const auto& b : layer.sortedBlockIndices()) {
    const auto* block = layer.block(b);
    const auto* first = reinterpret_cast<const uint8_t*>(&block->voxel(0));
    out.insert(out.end(), first, first + scx::maps::kBlockVoxels * sizeof(scx::maps::ScVoxel));
  }
  return out;
}

TEST(Recording, ReplaysBitForBit) {
  scx::learning::OraclePredictor oracle(run().gt, scx::core::ScVolumeOptions{});
  NoisyPredictor noisy(oracle, 3);
  for (scx::learning::ScPredictor* predictor :
       {static_cast<scx::learning::ScPredictor*>(&oracle), static_cast<scx::learning::ScPredictor*>(&noisy)}) {
    std::vector<scx::core::DepthFrame> frames;
    std::vector<ScPrediction> predictions;
    const auto recorded = record(*predictor, false, &frames, &predictions);
    const std::string path = scx::test::tempPath(predictor->kind() + ".screc");
    recorded.save(path);
    const auto loaded = std::make_shared<const scx::learning::Recording>(scx::learning::Recording::load(path));
    EXPECT_EQ(loaded->header(), recorded.header());
    ASSERT_EQ(loaded->frameCount(), frames.size());
    ASSERT_EQ(loaded->predictionCount(), predictions.size());

    // Depth re-rendered from the world, noise included, equals what the run saw.
    for (size_t k = 0; k < frames.size(); ++k) {
      const auto frame = loaded->depthFrame(k, &run().camera);
      EXPECT_EQ(frame.time, frames[k].time);
      EXPECT_TRUE(frame.T_W_C.matrix() == frames[k].T_W_C.matrix());
      ASSERT_EQ(frame.depth.size(), frames[k].depth.size());
      EXPECT_EQ(std::memcmp(frame.depth.data(), frames[k].depth.data(), frame.depth.size() * sizeof(float)), 0);
      EXPECT_EQ(frame.labels, frames[k].labels);
    }
    // ... which is no accident: another noise seed gives another depth.
    const auto other =
        scx::learning::renderFrame(run().camera, frames[0].T_W_C, frames[0].time, loaded->frame(0).noise_seed + 1);
    EXPECT_NE(other.depth, frames[0].depth);

    // The replay predictor returns the recorded predictions for the recorded frames.
    scx::learning::ReplayPredictor replay(loaded);
    EXPECT_EQ(replay.bypassesFusion(), predictor->bypassesFusion());
    size_t next = 0;
    for (size_t k = 0; k < frames.size(); ++k) {
      if (!loaded->predictionAt(frames[k].time)) continue;
      expectSamePrediction(replay.predict(loaded->depthFrame(k, &run().camera)), predictions[next++]);
    }
    EXPECT_EQ(next, predictions.size());

    // Every strategy fuses the replay into the same layer, byte for byte.
    for (const auto& kind : scx::maps::fusionKinds()) {
      scx::maps::FusionOptions o;
      o.kind = kind;
      const scx::maps::FusionStrategy fusion(o);
      scx::maps::ScLayer original(0.08), replayed(0.08);
      for (size_t i = 0; i < predictions.size(); ++i) {
        fusion.fuse(predictions[i], original);
        fusion.fuse(loaded->prediction(i), replayed);
      }
      EXPECT_EQ(layerBytes(replayed), layerBytes(original)) << kind;
    }

    // Saving what was loaded gives the same file.
    const std::string again = scx::test::tempPath(predictor->kind() + "_again.screc");
    loaded->save(again);
    EXPECT_EQ(scx::core::readFileBytes(again), scx::core::readFileBytes(path));
  }
}

TEST(Recording, StoresDepthOnRequest) {
  scx::learning::OraclePredictor oracle(run().gt, scx::core::ScVolumeOptions{});
  std::vector<scx::core::DepthFrame> frames;
  std::vector<ScPrediction> predictions;
  const std::string path = scx::test::tempPath("stored.screc");
  record(oracle, true, &frames, &predictions).save(path);
  const auto loaded = scx::learning::Recording::load(path);
  for (size_t k = 0; k < frames.size(); ++k) {
    const auto frame = loaded.depthFrame(k, nullptr);  // no camera needed
    EXPECT_EQ(frame.intrinsics.width, frames[k].intrinsics.width);
    EXPECT_EQ(std::memcmp(frame.depth.data(), frames[k].depth.data(), frame.depth.size() * sizeof(float)), 0);
    EXPECT_EQ(frame.labels, frames[k].labels);
  }
}

TEST(Recording, OracleRecordingsCompressWell) {
  scx::learning::OraclePredictor oracle(run().gt, scx::core::ScVolumeOptions{});
  std::vector<scx::core::DepthFrame> frames;
  std::vector<ScPrediction> predictions;
  const std::string path = scx::test::tempPath("size.screc");
  record(oracle, false, &frames, &predictions).save(path);
  // Uncompressed, 3 predictions of 60 x 60 x 36 voxels at 5 bytes would take 1.9 MB.
  EXPECT_LT(scx::core::readFileBytes(path).size(), 200000u);
}

TEST(Recording, RefusesCorruptedFiles) {
  scx::learning::OraclePredictor oracle(run().gt, scx::core::ScVolumeOptions{});
  std::vector<scx::core::DepthFrame> frames;
  std::vector<ScPrediction> predictions;
  const std::string path = scx::test::tempPath("corrupt.screc");
  record(oracle, false, &frames, &predictions).save(path);
  auto bytes = scx::core::readFileBytes(path);
  bytes[bytes.size() / 2] ^= 0x40;
  scx::core::writeFileAtomic(path, bytes.data(), bytes.size());
  EXPECT_THROW(scx::learning::Recording::load(path), scx::Error);
  scx::core::writeFileAtomic(path, bytes.data(), bytes.size() / 3);
  EXPECT_THROW(scx::learning::Recording::load(path), scx::Error);
}

TEST(Recording, ACorruptedBlockBehindAValidChecksumNamesTheFile) {
  scx::learning::OraclePredictor oracle(run().gt, scx::core::ScVolumeOptions{});
  std::vector<scx::core::DepthFrame> frames;
  std::vector<ScPrediction> predictions;
  const std::string path = scx::test::tempPath("corrupt_block.screc");
  record(oracle, false, &frames, &predictions).save(path);
  auto bytes = scx::core::readFileBytes(path);
  bytes.resize(bytes.size() - 4);
  bytes[bytes.size() - 8] ^= 0x40;  // inside the zlib stream of the last prediction
  const uint32_t crc = scx::core::crc32(bytes.data(), bytes.size());
  scx::core::writeFileAtomic(path, {{bytes.data(), bytes.size()}, {&crc, sizeof(crc)}});
  const auto recording = scx::learning::Recording::load(path);
  const size_t last = recording.predictionCount() - 1;
  EXPECT_EQ(scx::test::errorOf([&] { recording.prediction(last); }),
            path + ": prediction " + std::to_string(last) + ": compressed block is corrupted");
}

TEST(Recording, ReplayRefusesFramesOfAnotherRun) {
  scx::learning::OraclePredictor oracle(run().gt, scx::core::ScVolumeOptions{});
  std::vector<scx::core::DepthFrame> frames;
  std::vector<ScPrediction> predictions;
  auto recording = std::make_shared<const scx::learning::Recording>(record(oracle, false, &frames, &predictions));
  scx::learning::ReplayPredictor replay(recording);
  auto frame = frames[0];
  frame.time = 0.25;  // no prediction then
  EXPECT_THROW(replay.predict(frame), scx::Error);
  frame = frames[0];
  frame.T_W_C.translation().x() += 0.5;
  EXPECT_THROW(replay.predict(frame), scx::Error);
  EXPECT_THROW(recording->depthFrame(0, nullptr), scx::Error);  // not stored: needs the camera
}
