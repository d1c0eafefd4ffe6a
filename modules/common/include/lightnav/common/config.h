#pragma once
// Strict INI configuration on top of MRPT's CConfigFileMemory (kept out of this header).
//
// Syntax is MRPT/CConfigFile INI: "[section]" lines, "key = value" lines, comments after ';' or '#'.
// lightnav is stricter than MRPT: a line that is neither is an error (with its line number), section
// and key names are lower case [a-z0-9_.], a key appears once per section, and every key must be read
// by some algorithm's options (ConfigSection::rejectUnreadKeys) so that typos never pass silently.
//
// Errors are lightnav::Error with one line: "FILE: [section] key: what is wrong (expected ...)".
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lightnav {

class ConfigSection;

class Config {
 public:
  // Reads and syntax-checks a file. Throws Error if it is missing, unreadable, not text or malformed.
  static Config fromFile(const std::string& path);
  // Same for text already in memory; `source` names it in error messages.
  static Config fromText(const std::string& text, const std::string& source);

  Config();  // empty, source "<empty>"
  const std::string& source() const;

  std::vector<std::string> sections() const;  // in order of first appearance
  bool hasSection(const std::string& section) const;
  std::vector<std::string> keys(const std::string& section) const;  // in order of appearance
  bool has(const std::string& section, const std::string& key) const;
  std::string value(const std::string& section, const std::string& key) const;  // "" if absent

  // Adds or replaces a value (the command line's --set SECTION.KEY=VALUE).
  void set(const std::string& section, const std::string& key, const std::string& value);

  // A typed, strict reader for one section (the section may be absent: then defaults apply).
  ConfigSection section(const std::string& name) const;

  // Throws for the first section that is neither in `names` nor starts with one of `prefixes`.
  void rejectUnknownSections(const std::vector<std::string>& names,
                             const std::vector<std::string>& prefixes) const;

  // The effective settings: every key some reader asked for, with the value it used (the file's, or
  // the reader's default), in the order first read, sections in the order first read. This is how
  // every options struct writes itself back (MRPT's saveToConfigFile): load it from a Config, then
  // effective() holds each of its keys with the value it took, and loading the struct from that
  // text gives the same struct. A value set() after it was read is read anew. Numbers are written
  // so that they read back as the same double.
  Config effective() const;
  // The INI text of this configuration (sections and keys in order; `header` lines come first,
  // each written as a comment).
  std::string toText(const std::vector<std::string>& header = {}) const;

  // Throws Error "SOURCE: [section] key: message".
  [[noreturn]] void fail(const std::string& section, const std::string& key,
                         const std::string& message) const;

 private:
  friend class ConfigSection;
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// Bounds for a number read from a section; `what` describes the expected value for messages.
struct NumberRule {
  std::optional<double> min;       // inclusive lower bound
  std::optional<double> max;       // inclusive upper bound
  bool positive = false;           // strictly > 0
  static NumberRule any() { return {}; }
  static NumberRule positiveValue() { NumberRule r; r.positive = true; return r; }
  static NumberRule atLeast(double v) { NumberRule r; r.min = v; return r; }
  static NumberRule between(double lo, double hi) { NumberRule r; r.min = lo; r.max = hi; return r; }
};

// Reads keys of one section. Every read marks the key as known; rejectUnreadKeys() then names any
// key in the file that no reader asked for, with a "did you mean" hint among the known ones.
class ConfigSection {
 public:
  const std::string& name() const { return name_; }
  bool has(const std::string& key) const;

  double number(const std::string& key, double def, const NumberRule& rule = {});
  double requiredNumber(const std::string& key, const NumberRule& rule = {});
  long long integer(const std::string& key, long long def, long long min, long long max);
  bool flag(const std::string& key, bool def);
  std::string text(const std::string& key, const std::string& def);
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& options);
  // A list of numbers whose count is in [minCount, maxCount]; `meaning` e.g. "x y [yaw_deg]".
  std::vector<double> numbers(const std::string& key, const std::vector<double>& def,
                              std::size_t minCount, std::size_t maxCount, const std::string& meaning,
                              const NumberRule& rule = {});
  std::vector<double> requiredNumbers(const std::string& key, std::size_t minCount,
                                      std::size_t maxCount, const std::string& meaning,
                                      const NumberRule& rule = {});

  // Marks `key` as one the section accepts without reading it (for the did-you-mean hint of
  // rejectUnreadKeys, e.g. a key that only another variant of the section takes).
  void accept(const std::string& key);

  void rejectUnreadKeys() const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  friend class Config;
  ConfigSection(const Config& cfg, std::string name) : cfg_(cfg), name_(std::move(name)) {}
  std::vector<double> parseNumbers(const std::string& key, const std::string& raw,
                                   std::size_t minCount, std::size_t maxCount,
                                   const std::string& meaning, const NumberRule& rule) const;
  void checkRule(const std::string& key, double v, const NumberRule& rule) const;
  // Records the value a reader used for `key` (Config::effective).
  void used(const std::string& key, const std::string& value) const;
  Config cfg_;
  std::string name_;
  std::vector<std::string> read_;
};

}  // namespace lightnav
