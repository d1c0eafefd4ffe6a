#pragma once
// `localization = vslam`: the car's pose from its camera. Each RGB-D frame goes through the RGB-D
// tracker (lightnav::vslam, options from [vslam]); the camera pose it estimates becomes the car's
// planar pose through the camera's mount on the car. The tracker starts either from the known start
// pose, or (with a saved atlas) by relocalising in it: until a frame is found in the atlas every
// estimate is "not ok". Without an atlas, a tracker lost long enough starts a new map at its last
// pose: a guess (the car may have been moved), so from then on every estimate is "not ok" too.
#include <memory>
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/render/rgbd_frame.h"
#include "lightnav/world/scenario.h"

namespace lightnav::vslam {
class Atlas;
}

namespace lightnav::nav {

// The tracker's estimate from one frame.
// A loop the tracker found (a verified match of a new keyframe with an old one), closed or not.
struct LoopEvent {
  double t = 0;                 // capture time of the frame whose keyframe found it (s)
  int keyframe = -1, matched_keyframe = -1;
  double correction_m = 0, correction_deg = 0;  // how far the loop says the keyframe is off
  bool closed = false;          // the map was corrected (two agreeing detections)
};

struct CameraPoseEstimate {
  double t = 0;        // capture time (s, simulated)
  bool ok = false;     // tracked (false: lost; the pose is then the tracker's motion prediction)
  Pose2 car;           // the car's planar pose implied by the camera pose
  render::Pose3 camera;  // the camera's pose in the world (MRPT sensor convention)
  double sigma_xy = 0; // (m) 1-sigma of the camera position in the floor plane (largest axis)
};

class VisualLocalizer {
 public:
  // Throws lightnav::Error for a bad [vslam] section.
  VisualLocalizer(const world::Scenario& scenario, const render::PinholeIntrinsics& intrinsics,
                  const render::Pose3& sensorOnCar, const Pose2& carStart);
  // Relocalising in `atlas` (the start pose unknown). Throws lightnav::Error if the atlas was built
  // with another camera or pyramid.
  VisualLocalizer(const world::Scenario& scenario, const render::PinholeIntrinsics& intrinsics,
                  const render::Pose3& sensorOnCar, const vslam::Atlas& atlas);
  ~VisualLocalizer();

  // Tracks one frame (never throws for blank, textureless or depth-less frames: they are lost).
  const CameraPoseEstimate& addFrame(const render::RgbdFrame& frame);
  bool hasEstimate() const { return !estimates_.empty(); }
  const CameraPoseEstimate& latest() const { return estimates_.back(); }
  const std::vector<CameraPoseEstimate>& estimates() const { return estimates_; }
  std::size_t lostFrames() const;
  // Frames relocalised in the atlas (the first one included).
  std::size_t relocalizations() const { return relocalizations_; }
  // Times tracking was lost after a tracked frame (the search for the first pose is not one).
  std::size_t lostEpisodes() const { return lost_episodes_; }
  // The longest such loss: from its first lost frame to the next tracked one, or to the last frame
  // if it never ended (s).
  double longestLoss() const;
  // Index in estimates() of the first frame relocalised in the atlas, or -1.
  long firstRelocalizedFrame() const { return first_relocalized_; }
  // The tracker's loop closing so far: keyframes with a verified loop candidate, map corrections.
  std::size_t loopDetections() const;
  std::size_t loopClosures() const;
  const std::vector<LoopEvent>& loopEvents() const { return loop_events_; }
  // The tracker's map so far as an atlas.
  vslam::Atlas atlas() const;
  // The same, moved out of the tracker (vslam::Tracker::releaseAtlas): no frame is tracked after it.
  vslam::Atlas releaseAtlas();
  // estimates() with each tracked frame's poses re-derived from its keyframe anchor in `atlas` (this
  // tracker's map, e.g. after loop corrections and a full BA): T_wc = the keyframe's pose there times
  // the frame's pose relative to it when it was tracked. Lost frames stay as they were.
  std::vector<CameraPoseEstimate> reanchored(const vslam::Atlas& atlas) const;
  // The tracker's camera poses (T_wc) of the tracked frames as TUM text, stamped like a recording
  // (kSimulationEpoch + t): what `lightnav track --rawlog --known-start` writes for its recording.
  std::string trackedTrajectoryTum() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<CameraPoseEstimate> estimates_;
  std::vector<LoopEvent> loop_events_;
  long first_relocalized_ = -1;
  bool map_restarted_ = false;  // the tracker started a new map after the first: poses in an unknown frame
  std::size_t relocalizations_ = 0, lost_episodes_ = 0;
  double lost_since_ = -1;    // capture time of the current loss's first frame, < 0 when tracking
  double longest_loss_ = 0;   // of the ended losses (s)
};

}  // namespace lightnav::nav
