#pragma once
// The scenario a subcommand works on: the INI file plus the command line's overrides
// (--set SECTION.KEY=VALUE, and the shorthands --planner, --localization, --local-planner, --seed,
// --threads),
// fully validated, algorithm sections included, before anything runs or is written.
#include <string>
#include <vector>

#include "cli_args.h"
#include "lightnav/world/scenario.h"

namespace lightnav::cli {

// The option specs the scenario loader understands (subcommands add their own).
std::vector<OptionSpec> scenarioOptionSpecs();

// `shorthands`: also apply --planner, --localization, --local-planner, --seed and --threads (run, plan).
world::Scenario loadScenarioFromArgs(const std::string& path, const Args& args, bool shorthands = true);

// `s` with the --set overrides of `args` applied and everything validated again (for generated rooms).
world::Scenario withOverrides(const world::Scenario& s, const Args& args);
// `s` with `settings` (SECTION.KEY=VALUE each, in order) applied and everything validated again.
world::Scenario withSettings(const world::Scenario& s, const std::vector<std::string>& settings);

// One scenario per combination of the --sweep SECTION.KEY=V1,V2,... values of `args` (every
// combination when there are several), each named NAME@SECTION.KEY=V... (spaces in V as '_') and
// validated like the file; {s} without --sweep. `command` names the subcommand in messages.
std::vector<world::Scenario> sweepVariants(const world::Scenario& s, const Args& args, const std::string& command);

// The targets named by --target (a name, or "all"); the first target when absent.
std::vector<std::string> selectTargets(const world::Scenario& s, const Args& args);

}  // namespace lightnav::cli
