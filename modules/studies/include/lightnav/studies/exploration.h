#pragma once
// Frontier-based exploration, the default strategy of `lightnav map` (docs/mapping.md "Exploring"):
// on the grid built so far from the camera (mapping/frontiers.h), the next place to drive is the view
// pose that sees the most frontier for its path cost: candidate poses on a lattice of the cells the car
// can reach (mapping/costmap_paths.h: known free floor clear of occupied cells, unknown floor never
// treated as free), each scored by the frontier length it sees between view_min and view_max, in
// line of sight and within the camera's field of view at the best heading, against the path there.
// Frontiers looked at and still there afterwards are set aside (they cannot be resolved from where
// the car can go). The explorer also plans the drives back to places seen before (loop closing), to
// the places not driven near yet (views for relocalisation) and home. It only reads grids and poses: studies/mapping_drive.cpp drives the car.
#include <cstddef>
#include <optional>
#include <set>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::studies {

struct ExplorationOptions {
  double time_budget = 900;       // (s, simulated) exploring stops here; the map is then what it is
  double grid_resolution = 0.05;  // (m) cell side of the grid the explorer plans on
  double area_margin = 0.3;       // (m) frontier cells closer than this to a wall's inner face are no goal
  int min_frontier_cells = 4;     // smaller frontier clusters are noise
  double view_min = 1.6;          // (m) nearest distance a view pose looks at a frontier from (the camera
                                  // proves floor free only where its view spans the obstacle height band)
  double view_max = 3.2;          // (m) farthest (the grid reads depth to [mapping] range_max)
  double view_half_angle_deg = 25;  // (deg) frontier within this of the heading counts as seen
  double candidate_spacing = 0.25;  // (m) lattice of the candidate view poses
  double gain_weight = 3.0;       // (m of path per m of frontier seen) the trade of information against travel
  double min_gain = 0.4;          // (m of frontier) a view pose seeing less is not worth a drive
  double clearance = 0.35;        // (m) path cells keep this from occupied cells (the safe radius and a margin)
  double speed = 0.35;            // (m/s) forward speed while exploring (at most the car's v_max)
  double turn_rate = 0.5;         // (rad/s) turn-rate limit while driving to a goal (pure pursuit's arcs)
  double look_around_rate = 0.5;  // (rad/s) turn rate of a look-around on the spot (at most the car's omega_max)
  double replan_period = 2.0;     // (s) the path to the current goal is planned again on the grown grid
  double leg_time = 60;           // (s) a goal not reached in this time is given up
  double revisit_distance = 12;   // (m) driven since the last loop closure: drive back to a place seen before
  double revisit_age = 60;        // (s) a place revisited was seen at least this long ago
  bool return_home = true;        // at the end, back to the start pose (a last loop where the map began)
  // (m) with no frontier left, the car drives to each reachable place farther than this from
  // everywhere it has driven and looks around there, so that the atlas holds views from all over the
  // room: a car relocalises only where it sees what a keyframe saw. 0: never.
  double visit_distance = 1.5;
  double min_visit_area = 1.0;    // (m^2) a visit brings at least this much of such places within reach

  // Reads the explore_* keys of [mapping] (no check for unknown keys: MappingOptions does that).
  static ExplorationOptions readFrom(ConfigSection& section);
  // The online grid's options: the map's, at grid_resolution, with free floor also where the camera
  // sees only part of the height band (near the car: where it can drive next), except where a fuller
  // view saw an obstacle (partial_view_keeps_occupied).
  mapping::GridBuilderOptions onlineGrid(const mapping::GridBuilderOptions& mapGrid) const;
};

struct ExplorationGoal {
  Pose2 pose;                 // where to go and which way to look (rad)
  std::vector<Vec2> path;     // from the car, on passable cells
  double gain = 0;            // (m) frontier seen from there
  double path_cost = 0;       // (m, weighted by the costmap)
  std::vector<std::size_t> seen;  // the frontier buckets the pose looks at (see Explorer)
};

class Explorer {
 public:
  // `area`: the room's inner faces; `start`: where the car stands at the start (free floor).
  Explorer(const ExplorationOptions& options, const mapping::MapExtent& area, const Pose2& start, double safe_radius);

  // The car was at p: its footprint is free floor, whatever the camera saw.
  void markDriven(const Vec2& p);
  // The best frontier view pose, or nullopt when no reachable pose sees min_gain of frontier.
  std::optional<ExplorationGoal> nextGoal(const mapping::OccupancyGrid& grid, const Pose2& car) const;
  // The current goal on a grown grid: its path planned again, its gain counted again (at the best
  // heading); nullopt when it can no longer be reached or sees less than min_gain.
  std::optional<ExplorationGoal> refresh(const mapping::OccupancyGrid& grid, const Pose2& car,
                                         const ExplorationGoal& goal) const;
  // A path to the pose of `poses` cheapest to reach (within `tolerance` of it; the heading kept), or
  // nullopt when none can be reached on the grid. `credit` (m, one per pose, or empty) is taken off
  // each pose's path cost. Ties: the first.
  std::optional<ExplorationGoal> cheapestOf(const mapping::OccupancyGrid& grid, const Pose2& car,
                                            const std::vector<Pose2>& poses, double tolerance,
                                            const std::vector<double>& credit = {}) const;
  // The next visit: of the reachable places farther than visit_distance from everywhere the car has
  // driven (and from every visit given up, setAsideVisit), the reachable pose that brings the most
  // within visit_distance for its path cost (gain_weight m of path per m^2), at least min_visit_area;
  // heading as the path arrives. nullopt when there is none or visit_distance is 0.
  std::optional<ExplorationGoal> nextVisit(const mapping::OccupancyGrid& grid, const Pose2& car) const;
  // A visit that could not be reached: the places within visit_distance of it are no visit any more.
  void setAsideVisit(const ExplorationGoal& visit) { visits_set_aside_.push_back(visit.pose.position()); }
  // Sets aside the frontier buckets of `goal` that `grid` still holds as frontier (looked at from
  // the goal and still unresolved, or the goal was not reached): they are no longer counted.
  void setAside(const mapping::OccupancyGrid& grid, const ExplorationGoal& goal);
  // The frontier left on `grid` (m), what is set aside not counted.
  double frontierLength(const mapping::OccupancyGrid& grid) const;
  const ExplorationOptions& options() const { return o_; }

 private:
  ExplorationOptions o_;
  mapping::MapExtent area_;
  double safe_radius_;
  std::set<std::pair<int, int>> driven_;  // grid cells under the car's footprint so far (cx, cy at grid_resolution)
  std::set<std::size_t> set_aside_;       // frontier buckets (see bucketOf)
  std::vector<Vec2> driven_track_;        // where the car has been, a point per candidate_spacing driven
  std::vector<Vec2> visits_set_aside_;    // visits given up (setAsideVisit)
  struct Workspace;
  Workspace workspace(const mapping::OccupancyGrid& grid, const Pose2* car) const;  // car null: no paths
  std::size_t bucketOf(const Vec2& p) const;
};

}  // namespace lightnav::studies
