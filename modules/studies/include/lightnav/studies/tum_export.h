#pragma once
// `lightnav export-tum`: turns an MRPT rawlog of RGB-D observations (a `run --record` log, or any
// other) into a TUM RGB-D folder that any TUM-reading tool accepts: rgb/ and depth/ PNGs (depth
// 16-bit, 5000 per metre), rgb.txt and depth.txt ("timestamp filename"), and, when the log holds
// ground truth, groundtruth.txt with the camera's pose: from a planar CObservationRobotPose after
// each frame (the car, as lightnav records it) composed with that frame's sensor pose, or from a
// rig pose at its own time (as import-tum stores a TUM groundtruth.txt) composed with the last
// frame's. Timestamps are the observations' UNIX times. Streams the log frame by frame.
#include <cstddef>
#include <string>

namespace lightnav::studies {

struct TumExportSummary {
  std::size_t frames = 0;
  std::size_t ground_truth_poses = 0;
};

// Throws lightnav::Error for a missing, truncated or corrupt log, or an unwritable folder; the text
// index files are written last (atomically), so an interrupted export has no index.
TumExportSummary exportRawlogToTum(const std::string& rawlogPath, const std::string& dir);

}  // namespace lightnav::studies
