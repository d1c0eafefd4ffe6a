#pragma once
// The local planner's view of what the map does not hold: obstacles seen in the camera's depth
// frames that are neither walls nor mapped obstacles (a new box, a moving one). Depth frames are
// fused at the pose the car believes it has into an occupancy grid (mapping::GridBuilder: hits in a
// height band, free space along each bearing, so a box that moves on is cleared again); its occupied
// cells away from the walls and the mapped obstacles are grouped into rectangles (the mapping's
// obstacle extraction), each handed out as its covering circles. A group found again near where it
// was a moment earlier gets a velocity from the displacement, so the local planner can predict where
// a moving obstacle will be.
#include <memory>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/local/local_problem.h"
#include "lightnav/mapping/occupancy_grid.h"
#include "lightnav/planning/problem.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav::nav {

struct LocalObstacleLayerOptions {
  double resolution = 0.05;    // cell side of the layer's grid (m)
  double range = 3.0;          // depth points farther than this (horizontal) are not used (m)
  double z_min = 0.05;         // lowest obstacle point (m): above the floor's noise
  // Highest obstacle point (m): above a table's apron and top (0.64 to 0.75 m in the generated and
  // paper rooms). A table blocks the car over its whole footprint, and between two legs the apron is
  // all a depth camera sees of it: with 0.5 m, a table the map lacked (or held 0.5 m off) was seen
  // as four legs and the car drove in between (2 of 20 wrong-map rooms, seed 35000; 0.8: none).
  // Free space is proven only where the view spans the whole band: with a low camera from about 1 m
  // ahead for 0.8 m (0.5 m for 0.5 m), so a box that moved on is cleared from farther away.
  double z_max = 0.8;
  int pixel_stride = 8;        // every n-th depth pixel in both image directions
  // Occupied cells within this of a mapped obstacle's rectangle belong to it (m): mapping and
  // localisation errors, the sensor's noise.
  double known_margin = 0.15;
  double wall_margin = 0.15;   // cells this close to the room's walls are walls (m)
  // What was seen is kept between memory/2 and memory (s): long enough to pass beside a box out of
  // the camera's view, short enough that where a moving box was seen last (out of view now) does not
  // block the way for long. Two grids, started memory/2 apart, take every frame; the older answers.
  double memory = 3.0;
  double min_area = 0.01;      // smaller groups of cells are noise (m^2)
  // Velocities: a group's centre is compared with the nearest centre of the groups found about
  // `velocity_window` earlier (within `association_distance`, else it is new and static). A static
  // box's centre creeps while more of it comes into view, so speeds under `min_speed` count as zero.
  bool estimate_velocity = true;
  double velocity_window = 0.5;      // (s)
  double association_distance = 0.4; // (m)
  double min_speed = 0.15;           // (m/s)
  double max_speed = 1.0;            // estimated speeds above this are clamped (m/s)

  // Reads and validates [local_layer] (docs/scenario-format.md); unknown keys and out-of-range values
  // are Errors naming [local_layer] KEY.
  static LocalObstacleLayerOptions load(const Config& config);
};

class LocalObstacleLayer {
 public:
  // A layer over the room (walls at `room`), ignoring what `known` (the planner's map) holds.
  LocalObstacleLayer(const mapping::MapExtent& room, std::vector<planning::MapObstacle> known,
                     const LocalObstacleLayerOptions& options);
  ~LocalObstacleLayer();
  LocalObstacleLayer(LocalObstacleLayer&&) noexcept;
  LocalObstacleLayer& operator=(LocalObstacleLayer&&) noexcept;

  // Fuses one depth frame, its camera at `cameraInWorld` (the pose the car believes, MRPT convention).
  void addFrame(const render::RgbdFrame& frame, const render::Pose3& cameraInWorld);
  // The unmapped obstacles as discs at the time of the latest frame, with velocities. Recomputed
  // only when frames were added since the last call.
  const std::vector<local::LocalObstacle>& obstacles();
  // The same obstacles as the rectangles their discs cover (what a global re-plan takes).
  const std::vector<OrientedRect>& rectangles();
  std::size_t framesAdded() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::nav
