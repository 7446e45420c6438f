#include "scx/experiments/recording_view.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/run_folder.h"
#include "scx/experiments/viewer_outputs.h"
#include "scx/sim/world_loader.h"
#include "viewer_bytes.h"

namespace scx::experiments {
namespace {

namespace fs = std::filesystem;

// The override that makes the recorded scenario a replay of the recording; also the folder's marker.
std::string replayOverride(const std::string& recording_file) { return "mission.replay=" + recording_file; }

bool upToDate(const std::string& folder, const std::string& recording_file) {
  if (!runFinished(folder)) return false;
  RunSettings settings;
  try {
    settings = finishedRunSettings(folder);
  } catch (const Error&) {
    return false;  // a malformed marker: converted again
  }
  if (settings.overrides != std::vector<std::string>{replayOverride(recording_file)}) return false;
  std::error_code ec;
  const auto marker = fs::last_write_time(folder + "/" + kCompletionMarker, ec);
  return !ec && marker >= fs::last_write_time(recording_file, ec) && !ec;
}

}  // namespace

void writeRecordedFrames(const learning::Recording& recording, const sim::DepthCamera& camera,
                         const std::string& path) {
  ViewerBytes out;
  out.append("SCXVFRM1", 8);
  const size_t count = recording.frameCount();
  const core::CameraIntrinsics k = count ? recording.frame(0).intrinsics : camera.intrinsics();
  out.put(static_cast<uint32_t>(count));
  out.put(static_cast<uint32_t>(k.width));
  out.put(static_cast<uint32_t>(k.height));
  out.put(static_cast<float>(k.max_range));
  for (size_t i = 0; i < count; ++i) out.put(recording.frame(i).time);
  std::vector<uint8_t> image(static_cast<size_t>(k.width) * k.height);
  for (size_t i = 0; i < count; ++i) {
    const core::DepthFrame frame = recording.depthFrame(i, &camera);
    if (frame.intrinsics.width != k.width || frame.intrinsics.height != k.height)
      throw Error(path + ": the recording's frames change their image size (frame " + std::to_string(i) + ")");
    // 1..255 over (0, max_range], 0 no return: a display's resolution (2 cm at 5 m), a quarter of the floats.
    for (size_t p = 0; p < image.size(); ++p) {
      const double d = frame.depth[p];
      image[p] = d <= 0.0 ? 0 : static_cast<uint8_t>(std::clamp(std::lround(255.0 * d / k.max_range), 1L, 255L));
    }
    out.putAll(image);
  }
  writeGzipFile(path, out.raw);
}

void writeRecordedCompletions(const learning::Recording& recording, const std::string& path) {
  ViewerBytes out;
  out.append("SCXVCMP1", 8);
  out.put(static_cast<uint32_t>(recording.predictionCount()));
  for (size_t i = 0; i < recording.predictionCount(); ++i) {
    const core::ScPrediction p = recording.prediction(i);
    out.put(p.time);
    out.put(p.voxel_size);
    out.append(p.origin.data(), 12);
    out.append(p.dims.data(), 12);
    std::vector<uint8_t> occupied((p.voxelCount() + 7) / 8, 0), classes;
    for (size_t v = 0; v < p.voxelCount(); ++v) {
      if (!p.valid[v]) continue;
      const int label = p.argmax(v);
      if (label == static_cast<int>(core::SemanticClass::Empty)) continue;
      occupied[v / 8] |= static_cast<uint8_t>(1u << (v % 8));
      classes.push_back(static_cast<uint8_t>(label));
    }
    out.putAll(occupied);
    out.put(static_cast<uint32_t>(classes.size()));
    out.putAll(classes);
  }
  writeGzipFile(path, out.raw);
}

std::string recordingViewFolder(const std::string& recording_file) {
  const std::string file = fs::absolute(recording_file).lexically_normal().string();
  const std::string folder = file + ".view";
  if (upToDate(folder, file)) return folder;
  const learning::Recording recording = learning::Recording::load(file);
  YAML::Node root = YAML::Load(recording.header().scenario);
  core::applyOverride(root, replayOverride(file));
  const Scenario scenario = Scenario::fromYaml(root);
  prepareRunFolder(folder, /*force=*/true);
  Mission mission(scenario);
  const MissionResult result = mission.run();
  writeMissionOutputs(mission, result, folder);
  const sim::World world = sim::loadWorld(scenario.world);
  const sim::RayScene scene(world);
  const sim::DepthCamera camera(scene, scenario.camera);
  writeRecordedFrames(recording, camera, folder + "/viewer_frames.bin.gz");
  writeRecordedCompletions(recording, folder + "/viewer_completions.bin.gz");
  markRunFinished(folder, {"", {replayOverride(file)}, ""});
  return folder;
}

}  // namespace scx::experiments
