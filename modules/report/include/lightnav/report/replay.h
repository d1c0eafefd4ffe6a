#pragma once
// The run report's replay: the run as compact JSON (replayJson) and the page section that plays it
// (replaySectionHtml): one <canvas> drawn at the time of a slider, with a play/pause button. The
// canvas carries the drawn car pose as data-time, data-x, data-y, data-yaw (data-pose says whether
// it is the estimate the car drove on or, without one, the truth), updated on every draw; a recorded
// run's camera thumbnail of that time shows beside it (its <img> carries data-time); a `t`
// query parameter (report.html?t=12.5) moves the slider there at load, as a user's input would.
#include <string>

#include "lightnav/rig/scenario_run.h"
#include "lightnav/world/scenario.h"

namespace lightnav::report {

// The replay's sampling (s): its time steps are the first trajectory rows at or after each multiple
// of it, and the run's last row.
constexpr double kReplayPeriod = 0.1;

// The replay's data: room, car size, obstacles (a moving one's centre at every replay time), the
// global plan, the replay times, the true pose and, with vslam, the estimate at each, and the local
// planner's band at each (when the run recorded bands), and the camera thumbnails of a recorded run
// (JPEG data URIs with their times). Lengths and times rounded to 1 mm / 1 ms, angles to 1 mrad;
// same run, same bytes.
std::string replayJson(const world::Scenario& s, const rig::RunResult& r);

// The page section: controls, canvas, the data (`replay_json`) and the script that draws it.
std::string replaySectionHtml(const std::string& replay_json);

}  // namespace lightnav::report
