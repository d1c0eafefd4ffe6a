// lightnav export-tum: a rawlog of RGB-D observations as a TUM RGB-D folder.
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/error.h"
#include "lightnav/studies/tum_export.h"
#include "lightnav/render/rawlog_probe.h"
#include "output_dir.h"

namespace lightnav::cli {

int exportTumCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {
      {"out", true, false, "DIR for the TUM folder (required)"},
      {"help", false, false, "show this help"},
  };
  const Args args(argv, "export-tum", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav export-tum RUN.rawlog --out DIR\n"
                 "Writes rgb/ and depth/ PNGs (16-bit depth, 5000 per metre), rgb.txt, depth.txt and, when the\n"
                 "log has ground truth (lightnav run --record, lightnav import-tum), groundtruth.txt: the TUM\n"
                 "RGB-D layout.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().size() != 1) throw Error("export-tum: expected one RUN.rawlog (see lightnav export-tum --help)");
  const auto out = args.value("out");
  if (!out) throw Error("export-tum: --out DIR is required");
  checkOutputDirUsable(*out);
  render::probeRawlog(args.positional()[0]);  // a file MRPT's reader would crash on is an Error, not a crash
  const auto summary = studies::exportRawlogToTum(args.positional()[0], *out);
  std::cerr << "lightnav: export-tum: " << summary.frames << " frames, " << summary.ground_truth_poses
            << " ground-truth poses -> " << *out << "\n";
  return 0;
}

}  // namespace lightnav::cli
