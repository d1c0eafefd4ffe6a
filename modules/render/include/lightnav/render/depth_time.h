#pragma once
// The time of a frame's depth image when it differs from its colour image's, as a text comment just
// before the frame's CObservation3DRangeScan (CObservationComment, label "LIGHTNAV_DEPTH_TIME").
// MRPT's RGB-D observation has one timestamp (the colour image's); a TUM sequence's depth image is
// taken up to 20 ms apart from it, and the tracker uses the difference (docs/tracker.md, "depth
// timing"). `lightnav import-tum` writes these comments; vslam::RawlogFrames reads them. Other MRPT
// tools show them as comments and otherwise ignore them.
#include <optional>
#include <string>

namespace lightnav::render {

inline const char* const kDepthTimeLabel = "LIGHTNAV_DEPTH_TIME";

// "lightnav depth_time T" (UNIX time, s, printed to round-trip exactly).
std::string formatDepthTime(double unixTime);
// nullopt if `text` is not such a line; throws lightnav::Error naming `context` if it starts like
// one but is malformed.
std::optional<double> parseDepthTime(const std::string& text, const std::string& context);

}  // namespace lightnav::render
