#pragma once
// A TUM RGB-D sequence folder (https://vision.in.tum.de/data/datasets/rgbd-dataset/file_formats):
//   rgbd_assoc.txt   "t_rgb rgb/x.png t_depth depth/y.png" per line (used when present), or
//   rgb.txt, depth.txt  "timestamp filename" per line, associated here: each colour image with the
//                    nearest depth image at most 20 ms away (one-to-one, closest pairs first);
//   groundtruth.txt  optional, "timestamp tx ty tz qx qy qz qw".
// Lines starting with '#' and blank lines are skipped. Images are PNG (or JPEG) colour images and
// 16-bit depth PNGs (value / depth factor = metres, 0 = no reading).
//
// Every problem is a lightnav::Error with one line naming the file (and line), e.g.
//   "data/x/rgb.txt:7: expected 'timestamp filename', got 'abc'"
//   "data/x/depth/1.png (depth.txt line 9): not a 16-bit depth image (8-bit, 3 channels)"
#include <string>
#include <vector>

#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/rgbd_input.h"
#include "lightnav/vslam/trajectory.h"

namespace lightnav::vslam {

struct TumFrameEntry {
  double t_rgb = 0, t_depth = 0;
  std::string rgb_path, depth_path;   // full paths (folder joined with the listed names)
  std::string rgb_origin, depth_origin;  // "rgb.txt line 7" etc., for messages
};

class TumSequence {
 public:
  // Reads the lists, associates them, reads the ground truth if present and checks that every listed
  // image file exists (images are decoded only by load()). Throws Error on any problem, or if the
  // folder has no associated frame.
  static TumSequence open(const std::string& dir, double max_association_dt = 0.02);

  const std::string& dir() const { return dir_; }
  const std::string& association() const { return association_; }  // "rgbd_assoc.txt" | "rgb.txt + depth.txt"
  const std::vector<TumFrameEntry>& frames() const { return frames_; }
  std::size_t size() const { return frames_.size(); }
  const std::vector<StampedPose>& groundTruth() const { return truth_; }
  bool hasGroundTruth() const { return !truth_.empty(); }

  // Decodes frame i (timestamp = its colour image's) as grey + depth. Throws Error naming the file
  // if an image cannot be decoded, the depth image is not 16-bit single-channel, or the sizes differ
  // from each other or from the camera's.
  RgbdInput load(std::size_t i, const RgbdCamera& camera) const;

  // As load(), into `frame`, reusing its image buffers: a frame loop that keeps one RgbdInput saves
  // the page faults and zero-fills of two fresh megabyte-sized buffers per frame (about 1 ms). On a
  // throw `frame` is left partly written.
  void loadInto(std::size_t i, const RgbdCamera& camera, RgbdInput& frame) const;

 private:
  std::string dir_, association_;
  std::vector<TumFrameEntry> frames_;
  std::vector<StampedPose> truth_;
};

}  // namespace lightnav::vslam
