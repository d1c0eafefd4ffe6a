#include "cli_args.h"

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"

namespace lightnav::cli {

Args::Args(const std::vector<std::string>& argv, const std::string& command, const std::vector<OptionSpec>& specs) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back("--" + s.name);
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() < 2 || a.compare(0, 2, "--") != 0 || a == "--") {
      if (!a.empty() && a[0] == '-' && a.size() > 1 && a != "-")
        throw Error(command + ": unknown option '" + a + "'" + didYouMeanHint(a, names) + " (see lightnav " + command + " --help)");
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), val;
    bool inlineValue = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      val = name.substr(eq + 1);
      name = name.substr(0, eq);
      inlineValue = true;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    if (!spec)
      throw Error(command + ": unknown option '--" + name + "'" + didYouMeanHint("--" + name, names) +
                  " (see lightnav " + command + " --help)");
    if (spec->takes_value && !inlineValue) {
      if (i + 1 >= argv.size() || (argv[i + 1].rfind("--", 0) == 0))
        throw Error(command + ": option '--" + name + "' needs a value");
      val = argv[++i];
    } else if (!spec->takes_value && inlineValue) {
      throw Error(command + ": option '--" + name + "' takes no value");
    }
    auto& slot = values_[name];
    if (!slot.empty() && !spec->repeatable) throw Error(command + ": option '--" + name + "' given twice");
    slot.push_back(val);
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::vector<std::string> commaList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",") {
    if (c == ',') {
      if (!trim(cur).empty()) out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

std::string optionsHelp(const std::vector<OptionSpec>& specs) {
  std::string out;
  for (const auto& s : specs) {
    std::string left = "  --" + s.name + (s.takes_value ? " VALUE" : "");
    if (left.size() < 26) left.resize(26, ' ');
    out += left + " " + s.help + "\n";
  }
  return out;
}

}  // namespace lightnav::cli
