// Study tool (not a benchmark): the revisit pass (Atlas::closeRevisits) on a saved atlas, e.g. the
// one `lightnav map` wrote; prints what it found. The atlas on disk is not changed.
//   revisit_study ATLAS_DIR [KEY=VALUE ...]   ([vslam] options, e.g. loop_candidates=5)
#include <cstdio>
#include <string>

#include "lightnav/common/config.h"
#include "lightnav/common/error.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/tracker_options.h"

using namespace lightnav;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: revisit_study ATLAS_DIR [KEY=VALUE ...]\n");
    return 2;
  }
  try {
    Config cfg;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      const auto eq = a.find('=');
      cfg.set("vslam", a.substr(0, eq), eq == std::string::npos ? "" : a.substr(eq + 1));
    }
    vslam::Atlas atlas = vslam::Atlas::load(argv[1]);
    const vslam::RevisitReport r = atlas.closeRevisits(vslam::TrackerOptions::load(cfg));
    std::printf("%d keyframes checked, %d detections, %d confirmed, %d points fused, graph cost %.1f -> %.1f, %.0f ms\n",
                r.keyframes_checked, r.detections, r.confirmed, r.fused, r.graph_cost_before, r.graph_cost_after, r.ms);
  } catch (const Error& e) {
    std::fprintf(stderr, "revisit_study: %s\n", e.what());
    return 2;
  }
}
