#pragma once
// Writes a scenario back as an INI file that loadScenario reads into the same scenario (every value
// printed with enough digits to round-trip), so a generated run is reproducible from the file alone.
#include <string>

#include "lightnav/world/scenario.h"

namespace lightnav::world {

std::string scenarioToIni(const Scenario& s, const std::string& header_comment = "");

}  // namespace lightnav::world
