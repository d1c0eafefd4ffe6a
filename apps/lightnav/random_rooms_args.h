#pragma once
// --random N --seed S [--tables K] [--density D]: generated rooms, shared by generate and bench.
#include <string>
#include <vector>

#include "cli_args.h"
#include "lightnav/world/scenario.h"

namespace lightnav::cli {

std::vector<OptionSpec> randomRoomOptionSpecs();
// The rooms --random asks for (none without --random). `command` names the caller in errors.
std::vector<world::Scenario> randomRoomsFromArgs(const Args& args, const std::string& command);

}  // namespace lightnav::cli
