#include "lightnav/nav/run_metrics.h"

#include <algorithm>
#include <cmath>

namespace lightnav::nav {

OmegaStats omegaStats(const std::vector<RunSample>& samples, double deadband) {
  OmegaStats st;
  int lastSign = 0;
  double sumSq = 0;
  int n = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double w = samples[i].omega;
    st.max_abs = std::max(st.max_abs, std::abs(w));
    const int sign = w > deadband ? 1 : (w < -deadband ? -1 : 0);
    if (sign != 0) {
      if (lastSign != 0 && sign != lastSign) ++st.sign_changes;
      lastSign = sign;
    }
    if (i > 0) {
      const double dt = samples[i].t - samples[i - 1].t;
      if (dt > 0) {
        const double rate = (w - samples[i - 1].omega) / dt;
        sumSq += rate * rate;
        ++n;
      }
    }
  }
  st.rms_rate = n > 0 ? std::sqrt(sumSq / n) : 0.0;
  return st;
}

double drivenPathLength(const std::vector<RunSample>& samples) {
  double L = 0;
  for (std::size_t i = 1; i < samples.size(); ++i)
    L += (samples[i].pose.position() - samples[i - 1].pose.position()).norm();
  return L;
}

}  // namespace lightnav::nav
