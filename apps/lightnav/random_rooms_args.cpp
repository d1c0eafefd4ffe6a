#include "random_rooms_args.h"

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/world/room_generator.h"

namespace lightnav::cli {

std::vector<OptionSpec> randomRoomOptionSpecs() {
  return {
      {"random", true, false, "N generated rooms (K tables of random size, position and yaw; a path guaranteed)"},
      {"seed", true, false, "S, the generator's seed (default 1)"},
      {"tables", true, false, "K tables per generated room (default 9; the room side grows with sqrt(K))"},
      {"density", true, false, "tables per square metre (default 0.09, the paper room's)"},
  };
}

std::vector<world::Scenario> randomRoomsFromArgs(const Args& args, const std::string& command) {
  if (!args.has("random")) {
    for (const char* f : {"tables", "density"})
      if (args.has(f)) throw Error(command + ": --" + std::string(f) + " needs --random N");
    return {};
  }
  auto whole = [&](const char* flag, const std::string& def, long long lo, long long hi) {
    const std::string raw = args.value(flag).value_or(def);
    const auto v = parseInteger(raw);
    if (!v || *v < lo || *v > hi)
      throw Error(command + ": --" + flag + " " + raw + ": expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return *v;
  };
  const long long n = whole("random", "", 1, 1000000);
  const long long seed = whole("seed", "1", 0, (1ll << 62));
  world::RoomGeneratorOptions o;
  o.tables = int(whole("tables", "9", 0, 100000));
  if (const auto d = args.value("density")) {
    const auto v = parseDouble(*d);
    if (!v || *v <= 0 || *v > 1) throw Error(command + ": --density " + *d + ": expected a number in (0, 1] tables per m^2");
    o.density = *v;
  }
  std::vector<world::Scenario> rooms;
  for (long long i = 0; i < n; ++i) rooms.push_back(world::generateRandomRoom(o, std::uint64_t(seed), int(i)));
  return rooms;
}

}  // namespace lightnav::cli
