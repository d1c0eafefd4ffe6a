#pragma once
// Thinning a time series to one sample per period: the replay's poses, the kept TEB bands and the
// camera thumbnails are each the first sample at or after every multiple of their period.
#include <cmath>

namespace lightnav {

// The period bin of time t (s): floor(t / period), with a microsecond of slack so that a time on a
// multiple (0.3 = 3 x 0.1 in binary) falls in its own bin, not the one before.
inline long long periodBin(double t, double period) { return (long long)std::floor(t / period + 1e-6); }

// Whether a sample at t starts a new bin after the last of `kept` (samples with a time `t`, in
// order): the first sample always does.
template <class Samples>
bool startsNewPeriod(double t, const Samples& kept, double period) {
  return kept.empty() || periodBin(t, period) > periodBin(kept.back().t, period);
}

}  // namespace lightnav
