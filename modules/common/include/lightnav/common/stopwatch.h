#pragma once
// Wall-clock timing of the figures lightnav reports (plan, solve, load and track times). Wall time
// never enters a result: same input and seed, same bytes out but for these figures.
#include <chrono>

namespace lightnav {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds of wall time since t0.
inline double msSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
}

}  // namespace lightnav
