#include "lightnav/render/depth_time.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lightnav/common/error.h"

namespace lightnav::render {
namespace {
constexpr const char* kPrefix = "lightnav depth_time";
}  // namespace

std::string formatDepthTime(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s %.17g", kPrefix, t);
  return buf;
}

std::optional<double> parseDepthTime(const std::string& text, const std::string& context) {
  if (text.rfind(kPrefix, 0) != 0) return std::nullopt;
  std::istringstream in(text.substr(std::string(kPrefix).size()));
  double t = 0;
  std::string rest;
  in >> t;
  if (!in || (in >> rest) || !std::isfinite(t))
    throw Error(context + ": malformed depth time comment '" + text.substr(0, 120) + "' (expected 'lightnav depth_time T')");
  return t;
}

}  // namespace lightnav::render
