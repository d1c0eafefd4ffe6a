// libFuzzer target: the scenario INI loader on arbitrary text: what world::loadScenario does after
// reading the file (Config::fromText, the --set overrides, world::scenarioFromConfig), then the
// scenario's derived geometry. Leading lines "--set SECTION.KEY=VALUE" are taken as command-line
// overrides (world::parseOverride), the rest as the INI file; then the [render] and [vslam]
// sections as lightnav run and track read them. lightnav::Error is the expected rejection of bad input; any other exception, a crash or
// a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/error.h"
#include "lightnav/render/render_options.h"
#include "lightnav/vslam/tracker_options.h"
#include "lightnav/world/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<lightnav::world::ConfigOverride> overrides;
    while (text.compare(0, 6, "--set ") == 0) {
      const auto eol = text.find('\n');
      overrides.push_back(lightnav::world::parseOverride(text.substr(6, eol == std::string::npos ? std::string::npos : eol - 6)));
      text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
    }
    lightnav::Config cfg = lightnav::Config::fromText(text, "fuzz.ini");
    for (const auto& o : overrides) cfg.set(o.section, o.key, o.value);
    const lightnav::world::Scenario s = lightnav::world::scenarioFromConfig(cfg);
    for (const auto& o : s.obstacles) {
      (void)o.footprintAt(1.5);
      (void)o.distanceAt(s.car.start.position(), 2.5);
    }
    for (const auto& t : s.targets) (void)s.findTarget(t.name);
    // The algorithm sections lightnav run / track validate through their modules' options.
    (void)lightnav::render::RenderOptions::fromConfig(s.config);
    (void)lightnav::vslam::TrackerOptions::load(s.config);
  } catch (const lightnav::Error&) {
  }
  return 0;
}
