#pragma once
// (internal) What both mapping strategies share (mapping_drive.cpp's fixed route, exploration_drive.cpp's
// frontiers): the simulated car on the tracker's pose, the tracked frames kept for the final grid, a
// control cycle that records the run (the depth stop check under the navigator, as in every drive
// with a camera: rig::SimulatedRig), and the end of the drive (the atlas refined, the grid built at
// the refined poses).
#include <chrono>
#include <functional>
#include <utility>
#include <vector>

#include "lightnav/mapping/band_scan.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/nav/navigator.h"
#include "lightnav/rig/simulated_rig.h"
#include "lightnav/studies/mapping_drive.h"

namespace lightnav::studies {

class MappingSession {
 public:
  MappingSession(const world::Scenario& scenario, const mapping::MappingOptions& options,
                 std::function<void(const mapping::BandScan& onCar, const nav::CameraPoseEstimate&)> onFrame = {});
  const world::Scenario& scenario() const { return s_; }
  nav::RobotInterface& robot() { return rig_.robot(); }
  rig::SimulatedRig& rig() { return rig_; }
  // One navigator cycle, recorded; false when the drive must end (a collision with stop_on_collision:
  // result().reason is then "collision").
  bool cycle(nav::Navigator& navigator, nav::NavStatus& status);
  MappingDriveResult& result() { return r_; }
  // The drive is over: the atlas refined, the grid built at the refined poses, the metrics filled.
  MappingDriveResult finish();

 private:
  world::Scenario s_;
  mapping::MappingOptions options_;
  MappingDriveResult r_;
  rig::SimulatedRig rig_;
  std::vector<std::pair<mapping::BandScan, std::size_t>> kept_;  // band scan on the car, estimate index
  std::size_t observed_ = 0;  // frames whose estimate came into use: the next one's estimate index
  Pose2 last_kept_;           // the car's estimated pose at the last kept scan (ScanKeepingOptions)
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace lightnav::studies
