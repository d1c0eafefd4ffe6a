#include "lightnav/render/render_options.h"

#include "lightnav/common/text.h"

namespace lightnav::render {

RenderOptions RenderOptions::exact() {
  RenderOptions o;
  o.noise = false;
  o.edge_invalidation = false;
  return o;
}

RenderOptions RenderOptions::loadFrom(ConfigSection& sec) {
  RenderOptions o;
  o.noise = sec.flag("noise", o.noise);
  o.min_depth = sec.number("min_depth", o.min_depth, NumberRule::between(0.001, 60));
  // 65.535 m is the largest depth a uint16 millimetre image can hold.
  o.max_depth = sec.number("max_depth", o.max_depth, NumberRule::between(0.01, 65.535));
  if (o.max_depth <= o.min_depth)
    sec.fail("max_depth", formatNumber(o.max_depth) + " is not beyond min_depth " + formatNumber(o.min_depth) +
                              " (expected max_depth > min_depth, in metres)");
  o.depth_noise = sec.number("depth_noise", o.depth_noise, NumberRule::between(0, 0.1));
  o.edge_invalidation = sec.flag("edge_invalidation", o.edge_invalidation);
  o.edge_jump = sec.number("edge_jump", o.edge_jump, NumberRule::between(0.001, 1));
  o.image_noise = sec.number("image_noise", o.image_noise, NumberRule::between(0, 40));
  o.threads = int(sec.integer("threads", o.threads, 0, 64));
  sec.rejectUnreadKeys();
  return o;
}

RenderOptions RenderOptions::fromConfig(const Config& config) {
  ConfigSection sec = config.section("render");
  return loadFrom(sec);
}

}  // namespace lightnav::render
