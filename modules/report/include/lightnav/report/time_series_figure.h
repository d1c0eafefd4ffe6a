#pragma once
// The time-series figure of a run (timeseries.png, the paper's Fig. 9): stacked panels over the same
// time axis t (s): min_i h_i with the h = 0 safety line, omega, and x, y, theta of the true pose (with
// vslam also the estimate the controller drove on, dashed). Pure function of the samples: the same
// run gives the same bytes.
#include <string>
#include <vector>

#include "lightnav/nav/run_metrics.h"
#include "lightnav/report/top_view.h"  // Rgb

namespace lightnav::report {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Where the figure puts things, so readers (and tests) can find each panel's plot area.
struct TimeSeriesLayout {
  int width = 0, height = 0;
  std::vector<std::string> panels;  // y-axis labels, top to bottom
  std::vector<PixelRect> plots;     // each panel's plot area (inside its axes), same order
};
TimeSeriesLayout timeSeriesLayout();

// Series colours, for tests that look for a series in a panel.
inline constexpr Rgb kTrueSeriesColour{30, 90, 200};
inline constexpr Rgb kEstimateSeriesColour{235, 120, 20};
inline constexpr Rgb kMinHSeriesColour{200, 30, 30};

// The PNG bytes. `title` goes above the panels. Samples with has_estimate add the estimate series;
// non-finite values (min_h with no circles) leave gaps. theta is unwrapped (continuous) for reading.
std::string timeSeriesPng(const std::vector<nav::RunSample>& samples, const std::string& title);

}  // namespace lightnav::report
