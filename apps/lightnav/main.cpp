// lightnav: the command-line program. Thin: parses, calls the modules, prints.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "lightnav/common/error.h"
#include "lightnav/common/interrupt.h"
#include "lightnav/common/text.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

// One malloc arena for all threads unless the user set MALLOC_ARENA_MAX: glibc gives each thread
// that allocates its own arena and keeps what is freed in them resident, which put the whole-room
// mapping drive 115 MB higher (566 MB peak resident against 450 MB, the same atlas); on two cores
// the shared arena's lock cost no measurable time (docs/PERFORMANCE.md "Memory of the whole-room
// mapping drive").
void useOneMallocArena() {
#if defined(__GLIBC__)
  if (!std::getenv("MALLOC_ARENA_MAX")) mallopt(M_ARENA_MAX, 1);
#endif
}

const char* kUsage =
    "usage: lightnav SUBCOMMAND [args]\n"
    "  run SCENARIO.ini [--target NAME|all] [--planner P] [--seed N] [--out DIR] [--set SEC.KEY=VAL]...\n"
    "        drive the simulated car to a target; writes metrics.json, trajectory.csv, plan.csv, trajectory.png,\n"
    "        timeseries.png, report.html\n"
    "  plan SCENARIO.ini [--target NAME] [--planner P] [--out DIR]\n"
    "        global plan only, no simulation\n"
    "  bench SCENARIO.ini... [--planners cbf,apf,voronoi] [--targets all] [--repeat N] [--random N --seed S\n"
    "        [--tables K]] [--shard i/N] [--out DIR]     the comparison study: bench.csv, bench.md, compare.png,\n"
    "        report.html\n"
    "  bench-merge SHARD_DIR... --out DIR               join the outputs of bench --shard runs\n"
    "  generate --random N [--seed S] [--tables K] --out DIR   write generated rooms as scenario files\n"
    "  export-tum RUN.rawlog --out DIR                  a recorded run as a TUM RGB-D folder\n"
    "  import-tum DIR --out LOG.rawlog [--camera fr1|fr2|fr3|FILE.ini]   a TUM RGB-D folder as an MRPT rawlog\n"
    "        (images in LOG_Images/, as MRPT's RGB-D grabbers store them)\n"
    "  track (--tum DIR [--camera fr1|fr2|fr3|FILE.ini] | --rawlog FILE) [--no-epipolar-culling] [--set vslam.KEY=VAL]...\n"
    "        [--out DIR]   RGB-D tracker on a recorded sequence: trajectory.txt, metrics.json (ATE, RPE), trajectory.png\n"
    "  map SCENARIO.ini [--seed N] [--set mapping.KEY=VAL]... [--out DIR]\n"
    "        explore (or drive a route) on the tracker's pose: grid.pgm/yaml/gridmap, costmap.png, obstacles.csv, metrics.json\n"
    "  --help | --version;  lightnav SUBCOMMAND --help\n"
    "Exit codes: 0 success, 3 run finished without reaching the goal, 2 bad input, 1 internal failure.\n";

// The first line of an exception message: MRPT exceptions carry multi-line backtraces.
std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  useOneMallocArena();
  lightnav::installInterruptHandlers();
  try {
    if (args.empty()) {
      std::cerr << kUsage;
      return 2;
    }
    const std::string cmd = args.front();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (cmd == "--version") {
      std::cout << "lightnav " << LIGHTNAV_VERSION << "\n";
      return 0;
    }
    if (cmd == "run") return lightnav::cli::runCommand(rest);
    if (cmd == "plan") return lightnav::cli::planCommand(rest);
    if (cmd == "bench") return lightnav::cli::benchCommand(rest);
    if (cmd == "bench-merge") return lightnav::cli::benchMergeCommand(rest);
    if (cmd == "generate") return lightnav::cli::generateCommand(rest);
    if (cmd == "export-tum") return lightnav::cli::exportTumCommand(rest);
    if (cmd == "import-tum") return lightnav::cli::importTumCommand(rest);
    if (cmd == "track") return lightnav::cli::trackCommand(rest);
    if (cmd == "map") return lightnav::cli::mapCommand(rest);
    throw lightnav::Error("unknown subcommand '" + cmd + "'" +
                          lightnav::didYouMeanHint(cmd, {"run", "plan", "bench", "bench-merge", "generate", "export-tum", "import-tum", "track", "map"}) +
                          " (see lightnav --help)");
  } catch (const lightnav::Error& e) {
    std::cerr << "lightnav: error: " << e.what() << "\n";
    return 2;
  } catch (const lightnav::Interrupted&) {
    std::cerr << "lightnav: interrupted: outputs completed so far are kept, nothing partial was written\n";
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "lightnav: internal error: " << firstLine(e.what()) << "\n";
    return 1;
  }
}
