#include "scx/experiments/run_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::experiments {
namespace {

namespace fs = std::filesystem;

std::string markerPath(const std::string& dir) { return dir + "/" + kCompletionMarker; }

// An interrupted atomic write leaves <name>.tmp.<host>.<pid> (core/files.h).
bool isTemporaryOf(const std::string& name, const std::string& file) { return name.rfind(file + ".tmp.", 0) == 0; }

}  // namespace

const std::vector<std::string>& runFileNames() {
  static const std::vector<std::string> names = {"metrics.csv",
                                                 "summary.json",
                                                 "trajectory.csv",
                                                 "trajectory.tum",
                                                 "measured.bt",
                                                 kMotionRecordsFile,
                                                 kOldMotionRecordsFile,
                                                 "measured.map",
                                                 "sc_layer.map",
                                                 "measured_mesh.ply",
                                                 "sc_voxels.ply",
                                                 "coverage.dat",
                                                 "coverage.gp",
                                                 "coverage.png",
                                                 "coverage.pdf",
                                                 "quality.dat",
                                                 "quality.gp",
                                                 "quality.png",
                                                 "quality.pdf",
                                                 "path.dat",
                                                 "path.gp",
                                                 "path.png",
                                                 "path.pdf",
                                                 "path_image.png",
                                                 "recording.screc",
                                                 "viewer_sc.bin.gz",
                                                 "viewer_mesh.bin.gz",
                                                 "viewer_world.bin.gz",
                                                 "viewer_planner.bin.gz",
                                                 "viewer_frames.bin.gz",
                                                 "viewer_completions.bin.gz",
                                                 kCompletionMarker};
  return names;
}

std::string motionRecordsPath(const std::string& dir) {
  const std::string path = dir + "/" + kMotionRecordsFile;
  const std::string old = dir + "/" + kOldMotionRecordsFile;
  std::error_code ec;
  return !fs::exists(path, ec) && fs::exists(old, ec) ? old : path;
}

void prepareRunFolder(const std::string& dir, bool force) {
  core::makeDirectories(dir);
  std::error_code ec;
  std::vector<std::string> present;
  for (const auto& entry : fs::directory_iterator(dir, ec)) present.push_back(entry.path().filename().string());
  if (ec) throw Error(dir + ": cannot list the folder: " + ec.message());
  if (!present.empty() && !force)
    throw Error(dir + ": the output folder is not empty (it holds " + present.front() +
                (present.size() > 1 ? " and " + std::to_string(present.size() - 1) + " more" : "") +
                "); --force replaces scx's own files there");
  // The marker goes first: from here on the folder holds no finished run.
  for (const std::string& name : present)
    if (name == kCompletionMarker) fs::remove(markerPath(dir), ec);
  for (const std::string& name : present)
    for (const std::string& own : runFileNames())
      if (name == own || isTemporaryOf(name, own)) {
        fs::remove(dir + "/" + name, ec);
        if (ec) throw Error(dir + "/" + name + ": cannot remove: " + ec.message());
      }
  // Found now rather than after the whole mission.
  const std::string probe = dir + "/.scx-write-probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(dir + ": the output folder is not writable: " + std::strerror(errno));
  ::close(fd);
  fs::remove(probe, ec);
}

bool runFinished(const std::string& dir) { return fs::exists(markerPath(dir)); }

void markRunFinished(const std::string& dir, const RunSettings& settings) {
  const nlohmann::json marker = {
      {"config", settings.config}, {"overrides", settings.overrides}, {"record", settings.record}};
  core::writeTextAtomic(markerPath(dir), marker.dump(2) + "\n");
}

RunSettings finishedRunSettings(const std::string& dir) {
  const std::string path = markerPath(dir);
  try {
    const nlohmann::json j = nlohmann::json::parse(core::readText(path));
    RunSettings s;
    s.config = j.at("config").get<std::string>();
    s.overrides = j.at("overrides").get<std::vector<std::string>>();
    s.record = j.at("record").get<std::string>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": malformed completion marker (" + e.what() + ")");
  }
}

}  // namespace scx::experiments
