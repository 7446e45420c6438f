#pragma once
// A run's folder (scx explore --out): the files scx writes there (experiments/mission_outputs.h,
// the recording a sweep asks for, the completion marker), and the marker itself, complete.json,
// written after every other output and fsynced. A run is finished when, and only when, its marker
// exists: resume, `scx sweep --status` and `scx report` trust nothing else, so a run killed at any
// point is rerun rather than counted.
#include <string>
#include <vector>

namespace scx::experiments {

inline constexpr const char* kCompletionMarker = "complete.json";
// The motions the planner returned, one row each (mission_outputs.h); runs written before its
// rename hold nbv.csv.
inline constexpr const char* kMotionRecordsFile = "motions.csv";
inline constexpr const char* kOldMotionRecordsFile = "nbv.csv";

// A run folder's motion records: motions.csv, or an older run's nbv.csv where only that exists.
std::string motionRecordsPath(const std::string& dir);

// What a run was made with, as scx explore was given it; recorded in the marker.
struct RunSettings {
  std::string config;
  std::vector<std::string> overrides;  // --set assignments, in order
  std::string record;                  // --record, or empty
};

// The names scx writes in a run folder (`--force` clears these and nothing else).
const std::vector<std::string>& runFileNames();

// Before a mission flies: creates `dir`; refuses (scx::Error) a folder holding anything unless
// `force`, which removes scx's own files (runFileNames(), and temporaries of an interrupted write)
// and keeps everything else; then checks that a file can be written there.
void prepareRunFolder(const std::string& dir, bool force);

bool runFinished(const std::string& dir);
// Writes the marker; call it after every other output is in place.
void markRunFinished(const std::string& dir, const RunSettings& settings);
// The settings recorded in the marker (scx::Error naming the file when it is malformed).
RunSettings finishedRunSettings(const std::string& dir);

}  // namespace scx::experiments
