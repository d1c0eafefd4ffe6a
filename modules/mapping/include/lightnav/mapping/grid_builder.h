#pragma once
// Builds the occupancy grid of a mapping drive from RGB-D frames, each at the camera pose the caller
// gives (the tracker's estimate in `lightnav map`, the true pose in tests). Inside, the evidence is
// fused in MRPT's COccupancyGridMap2D (log-odds cells, Bayesian updates); this header keeps MRPT out.
//
// Per frame (docs/mapping.md): every `pixel_stride`-th depth pixel is back-projected to the world.
// Points with z in [z_min, z_max] within `range_max` (horizontal distance) are obstacle hits: legs,
// aprons, table tops and walls, not the floor. The points are binned by bearing; along each bearing
// the cells up to the nearest hit (or, with no hit, up to the farthest point seen) are free, but only
// from the distance on where the camera's vertical field of view spans the whole height band (nearer,
// an obstacle in the band could be above or below the view, so a ray passing there proves nothing).
// A cell gets at most one update per frame, occupied winning over free.
//
// `ray_casting = mrpt_scan` instead turns each frame into one horizontal CObservation2DRangeScan (a
// bin's range: its nearest hit; bins without a hit: invalid) and lets MRPT's insertObservation trace
// it (free along each valid ray, its end occupied; other hits behind it are not used). It is kept to
// measure against (docs/mapping.md): it has no notion of the height band's visibility.
#include <cstdint>
#include <memory>

#include "lightnav/common/config.h"
#include "lightnav/mapping/band_scan.h"
#include "lightnav/mapping/occupancy_grid.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav::mapping {

struct GridBuilderOptions {
  double resolution = 0.02;     // cell side (m)
  double z_min = 0.05;          // lowest height of an obstacle point (m): above floor noise
  double z_max = 1.0;           // highest height of an obstacle point (m)
  double range_max = 4.0;       // farthest horizontal distance used, hits and free space (m)
  int pixel_stride = 4;         // every n-th pixel in both image directions
  double hit_probability = 0.7;   // P(occupied) of one frame's hit in a cell
  double miss_probability = 0.4;  // P(occupied) of one frame's free pass through a cell
  bool free_needs_full_band = true;  // free only where the view spans [z_min, z_max] (see above)
  // With free_needs_full_band false: nearer than where the view spans the band, a ray frees only
  // cells that hold no occupied evidence (P(occupied) <= 0.5). Such a ray may pass under a table's
  // apron, which a view from farther saw: freeing it there let an exploring car into a table.
  bool partial_view_keeps_occupied = false;
  enum class RayCasting { Own, MrptScan } ray_casting = RayCasting::Own;
  double occupied_thresh = 0.65;  // grid()'s cell states (map_server's thresholds)
  double free_thresh = 0.196;
  double fill_holes_max_area = 2.0;  // (m^2) fillEnclosedHoles on grid(); 0: off

  // Reads the keys above from `section` (no check for unknown keys: MappingOptions does that).
  static GridBuilderOptions readFrom(ConfigSection& section);
};

class GridBuilder {
 public:
  // An empty grid (every cell unknown) over `extent`, e.g. the room plus a margin.
  GridBuilder(const MapExtent& extent, const GridBuilderOptions& options);
  ~GridBuilder();
  GridBuilder(GridBuilder&&) noexcept;
  GridBuilder& operator=(GridBuilder&&) noexcept;

  // Fuses one frame's depth, the camera at `cameraInWorld` (MRPT convention, see rgbd_frame.h). The
  // frame's own pose fields are not read. Points outside the grid are dropped. Throws
  // std::invalid_argument if the depth image does not match the frame's intrinsics.
  void insert(const render::RgbdFrame& frame, const render::Pose3& cameraInWorld);
  // Fuses a frame's band scan (band_scan.h) with its base at `base` in the world: the same cells as
  // inserting the frame at the camera pose the base gives, up to the hits' 5 mm grid. Throws
  // std::invalid_argument if the scan was made with other z_min, z_max or range_max.
  void insert(const BandScan& scan, const Pose2& base);

  std::uint64_t framesInserted() const;
  const GridBuilderOptions& options() const;

  // The fused grid with the options' thresholds, enclosed holes filled (fill_holes_max_area).
  OccupancyGrid grid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::mapping
