// lightnav import-tum: a TUM RGB-D folder as an MRPT rawlog with externally stored images.
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/studies/tum_import.h"
#include "output_dir.h"
#include "tum_args.h"

namespace lightnav::cli {

int importTumCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {
      {"out", true, false, "LOG.rawlog to write (required); its images go to LOG_Images/ beside it"},
      {"camera", true, false, "fr1 | fr2 | fr3 | FILE.ini ([intrinsics] fx fy cx cy ...); default from the folder name"},
      {"max-frames", true, false, "N: import only the first N frames"},
      {"help", false, false, "show this help"},
  };
  const Args args(argv, "import-tum", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav import-tum DIR --out LOG.rawlog [--camera fr1|fr2|fr3|FILE.ini] [--max-frames N]\n"
                 "Writes a TUM RGB-D sequence folder as an MRPT rawlog in the form MRPT's RGB-D grabbers give:\n"
                 "one CObservation3DRangeScan per frame (the camera's intrinsics and distortion, the colour\n"
                 "image's timestamp) whose colour and depth images are stored outside the log, in LOG_Images/\n"
                 "(the TUM colour PNG as it is, the depth as MRPT's .bin range file in the TUM units), and the\n"
                 "ground truth as CObservationRobotPose. `lightnav track --rawlog LOG.rawlog` then tracks it as\n"
                 "`lightnav track --tum DIR` does. Exit 0: done; 2: bad input (nothing written).\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().size() != 1) throw Error("import-tum: expected one TUM folder DIR (see lightnav import-tum --help)");
  const std::string dir = args.positional()[0];
  const auto out = args.value("out");
  if (!out) throw Error("import-tum: --out LOG.rawlog is required");
  if (out->empty() || out->back() == '/') throw Error("import-tum: --out " + *out + ": expected a file name LOG.rawlog");
  long maxFrames = -1;
  if (const auto v = args.value("max-frames")) {
    const auto n = parseInteger(*v);
    if (!n || *n < 1) throw Error("import-tum: --max-frames " + *v + ": expected a positive integer");
    maxFrames = long(*n);
  }
  const vslam::RgbdCamera camera = tumCameraFor("import-tum", dir, args.value("camera").value_or(""));
  const auto slash = out->rfind('/');
  if (slash != std::string::npos && slash > 0) checkOutputDirUsable(out->substr(0, slash));
  const auto summary = studies::importTumToRawlog(dir, camera, *out, maxFrames);
  std::cerr << "lightnav: import-tum: " << summary.frames << " frames, " << summary.ground_truth_poses
            << " ground-truth poses -> " << *out << " (images in " << summary.images_dir << ")\n";
  return 0;
}

}  // namespace lightnav::cli
