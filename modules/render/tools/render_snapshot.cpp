// Renders one frame of a scenario and writes it as PNGs: OUT_DIR/render_rgb.png (colour) and
// OUT_DIR/render_depth.png (depth through a colour map, 0 to the sensor's max_depth; invalid black).
//   lightnav_render_snapshot SCENARIO.ini OUT_DIR [x y yaw_deg]     (default: the car's start pose)
// Used to make the documentation's example images (docs/rendering.md).
#include <cstdlib>
#include <iostream>
#include <string>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/render/frame_images.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"

int main(int argc, char** argv) {
  using namespace lightnav;
  if (argc != 3 && argc != 6) {
    std::cerr << "usage: " << argv[0] << " SCENARIO.ini OUT_DIR [x y yaw_deg]\n";
    return 2;
  }
  try {
    const world::Scenario scenario = world::loadScenario(argv[1]);
    Pose2 pose = scenario.car.start;
    if (argc == 6) {
      const auto x = parseDouble(argv[3]), y = parseDouble(argv[4]), yaw = parseDouble(argv[5]);
      if (!x || !y || !yaw) throw Error("pose: expected three numbers x y yaw_deg");
      pose = {*x, *y, deg2rad(*yaw)};
    }
    const render::RenderOptions options = render::RenderOptions::fromConfig(scenario.config);
    render::Renderer renderer(scenario, options);
    const render::RgbdFrame frame = renderer.render(pose, 0.0, 0);
    makeDirectories(argv[2]);
    render::saveRgbPng(frame, joinPath(argv[2], "render_rgb.png"));
    render::saveDepthColourPng(frame, joinPath(argv[2], "render_depth.png"), options.max_depth);
    return 0;
  } catch (const Error& e) {
    std::cerr << "lightnav_render_snapshot: error: " << e.what() << "\n";
    return 2;
  }
}
