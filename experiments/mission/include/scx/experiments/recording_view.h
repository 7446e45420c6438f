#pragma once
// `scx view FILE.screc`: a recording (`scx explore --record`, learning/recording.h) as a run folder
// the viewer shows. The recording is replayed (its scenario with mission.replay = FILE: the recorded
// frames integrated and the recorded completions fused as they came), which writes a run's usual
// files, and beside them the frames' depth (viewer_frames.bin.gz) and the completions
// (viewer_completions.bin.gz) for the page to show on the same time slider (formats in
// viewer_outputs.h). The folder is FILE.view/ beside the recording; it is reused while it is
// finished (run_folder.h) and newer than the recording, and rebuilt otherwise.
#include <string>

#include "scx/learning/recording.h"
#include "scx/sim/depth_camera.h"

namespace scx::experiments {

// The folder of the recording's view, converted first where needed; throws scx::Error naming the
// file when it is no recording or the folder cannot be written.
std::string recordingViewFolder(const std::string& recording_file);

// The two files of the recording's own content. `camera` re-renders frames whose depth the recording
// does not store (Recording::depthFrame).
void writeRecordedFrames(const learning::Recording& recording, const sim::DepthCamera& camera, const std::string& path);
void writeRecordedCompletions(const learning::Recording& recording, const std::string& path);

}  // namespace scx::experiments
