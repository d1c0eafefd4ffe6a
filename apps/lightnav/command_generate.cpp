// lightnav generate: write generated random rooms as scenario INI files.
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/world/scenario_writer.h"
#include "output_dir.h"
#include "random_rooms_args.h"

namespace lightnav::cli {

int generateCommand(const std::vector<std::string>& argv) {
  auto specs = randomRoomOptionSpecs();
  specs.push_back({"out", true, false, "DIR for the scenario files (required)"});
  specs.push_back({"help", false, false, "show this help"});
  const Args args(argv, "generate", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav generate --random N [--seed S] [--tables K] [--density D] --out DIR\n"
                 "Writes N random rooms as DIR/random_<S>_<i>.ini; running one reproduces the bench run of it.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (!args.positional().empty()) throw Error("generate: unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("random")) throw Error("generate: --random N is required");
  const auto out = args.value("out");
  if (!out) throw Error("generate: --out DIR is required");
  checkOutputDirUsable(*out);
  const auto rooms = randomRoomsFromArgs(args, "generate");
  makeDirectories(*out);
  for (const auto& s : rooms) writeFileAtomically(joinPath(*out, s.name + ".ini"), world::scenarioToIni(s));
  std::cerr << "lightnav: generate: " << rooms.size() << " room(s) -> " << *out << "\n";
  return 0;
}

}  // namespace lightnav::cli
