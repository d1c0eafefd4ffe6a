#pragma once
// Command-line arguments of one subcommand: positional arguments and --options, each declared by
// the subcommand so that an unknown or misspelt flag is an error with a "did you mean" hint.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lightnav::cli {

struct OptionSpec {
  std::string name;       // without the leading "--"
  bool takes_value;       // --name VALUE (or --name=VALUE)
  bool repeatable;        // may be given more than once (e.g. --set)
  std::string help;
};

class Args {
 public:
  // Parses argv[first..]; throws lightnav::Error naming the offending argument.
  Args(const std::vector<std::string>& argv, const std::string& command, const std::vector<OptionSpec>& specs);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_;
};

std::string optionsHelp(const std::vector<OptionSpec>& specs);

// The comma-separated items of an option's value, each trimmed (spaces inside an item are kept);
// empty items are dropped.
std::vector<std::string> commaList(const std::string& s);

}  // namespace lightnav::cli
