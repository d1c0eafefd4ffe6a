#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/nav/local_planner.h"

namespace lightnav::nav {

// Each local planner's factory lives in its own source file.
std::unique_ptr<LocalPlanner> makeGlobalControllerLocalPlanner(const Config& config);
std::unique_ptr<LocalPlanner> makeTebLocalPlanner(const Config& config);

const LocalPlannerRegistry& LocalPlannerRegistry::builtin() {
  static const LocalPlannerRegistry registry = [] {
    LocalPlannerRegistry r;
    // One line per local planner.
    r.add("teb", &makeTebLocalPlanner);
    r.add("none", &makeGlobalControllerLocalPlanner);
    return r;
  }();
  return registry;
}

void LocalPlannerRegistry::add(const std::string& name, LocalPlannerFactory factory) {
  for (auto& e : entries_)
    if (e.first == name) {
      e.second = std::move(factory);
      return;
    }
  entries_.emplace_back(name, std::move(factory));
}

std::vector<std::string> LocalPlannerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.first);
  return out;
}

bool LocalPlannerRegistry::has(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.first == name) return true;
  return false;
}

// " (did you mean 'x'?) (expected a | b)": what an unknown name's message ends with.
std::string LocalPlannerRegistry::unknownNameHint(const std::string& name) const {
  std::string list;
  for (const auto& n : names()) list += (list.empty() ? "" : " | ") + n;
  return didYouMeanHint(name, names()) + " (expected " + list + ")";
}

std::unique_ptr<LocalPlanner> LocalPlannerRegistry::make(const std::string& name, const Config& config) const {
  for (const auto& e : entries_)
    if (e.first == name) return e.second(config);
  throw Error("local planner '" + name + "' is not available" + unknownNameHint(name));
}

void LocalPlannerRegistry::requireKnown(const Config& config, const std::string& name) const {
  if (!has(name)) config.fail("run", "local_planner", "'" + name + "' is not a valid choice" + unknownNameHint(name));
}

void LocalPlannerRegistry::validateSections(const Config& config) const {
  for (const auto& e : entries_) e.second(config);
}

}  // namespace lightnav::nav
