#include "lightnav/common/config.h"

#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <mutex>
#include <sstream>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"

namespace lightnav {

struct Config::Impl {
  std::string source = "<empty>";
  std::vector<std::string> sectionOrder;
  struct Key {
    std::string section, key;
    int line;  // 0 for values set from the command line
  };
  std::vector<Key> keyOrder;
  mrpt::config::CConfigFileMemory store;  // the values themselves
  // What the readers used (effective()): (section, key, value) in the order first read. Readers may
  // run on several threads (a shared Config), hence the lock.
  struct Used {
    std::string section, key, value;
  };
  std::mutex usedLock;
  std::vector<Used> used;
};

namespace {

bool isName(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
  });
}

// Drops a comment that starts at ';' or '#' (at line start or after whitespace).
std::string stripComment(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if ((line[i] == ';' || line[i] == '#') && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t'))
      return line.substr(0, i);
  }
  return line;
}

bool looksBinary(const std::string& text) {
  for (unsigned char c : text) {
    if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f')) return true;
  }
  return false;
}

}  // namespace

Config::Config() : impl_(std::make_shared<Impl>()) {}

Config Config::fromFile(const std::string& path) { return fromText(readWholeFile(path), path); }

Config Config::fromText(const std::string& text, const std::string& source) {
  Config cfg;
  Impl& im = *cfg.impl_;
  im.source = source;
  if (looksBinary(text)) throw Error(source + ": not a text INI file (binary data)");
  std::istringstream in(text);
  std::string line, section;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trim(stripComment(line));
    if (t.empty()) continue;
    const std::string where = source + ":" + std::to_string(lineNo) + ": ";
    if (t.front() == '[') {
      if (t.back() != ']') throw Error(where + "malformed section header '" + t + "' (expected [name])");
      section = trim(t.substr(1, t.size() - 2));
      if (!isName(section))
        throw Error(where + "bad section name '" + section + "' (expected lower-case letters, digits, '_' or '.')");
      if (std::find(im.sectionOrder.begin(), im.sectionOrder.end(), section) != im.sectionOrder.end())
        throw Error(where + "[" + section + "] appears twice (expected each section once)");
      im.sectionOrder.push_back(section);
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos)
      throw Error(where + "cannot parse '" + t.substr(0, 60) + "' (expected key = value or [section])");
    const std::string key = trim(t.substr(0, eq));
    const std::string value = trim(t.substr(eq + 1));
    if (section.empty()) throw Error(where + "key '" + key + "' before any [section]");
    if (!isName(key))
      throw Error(where + "[" + section + "] bad key name '" + key + "' (expected lower-case letters, digits, '_')");
    if (cfg.has(section, key))
      throw Error(where + "[" + section + "] " + key + ": set twice (expected once per section)");
    im.keyOrder.push_back({section, key, lineNo});
    im.store.write(section, key, value);
  }
  return cfg;
}

const std::string& Config::source() const { return impl_->source; }

std::vector<std::string> Config::sections() const { return impl_->sectionOrder; }

bool Config::hasSection(const std::string& s) const {
  const auto& o = impl_->sectionOrder;
  return std::find(o.begin(), o.end(), s) != o.end();
}

std::vector<std::string> Config::keys(const std::string& section) const {
  std::vector<std::string> out;
  for (const auto& k : impl_->keyOrder)
    if (k.section == section) out.push_back(k.key);
  return out;
}

bool Config::has(const std::string& section, const std::string& key) const {
  return std::any_of(impl_->keyOrder.begin(), impl_->keyOrder.end(),
                     [&](const Impl::Key& k) { return k.section == section && k.key == key; });
}

std::string Config::value(const std::string& section, const std::string& key) const {
  if (!has(section, key)) return "";
  return impl_->store.read_string(section, key, "");
}

void Config::set(const std::string& section, const std::string& key, const std::string& value) {
  if (!isName(section) || !isName(key))
    throw Error("--set " + section + "." + key + ": bad name (expected SECTION.KEY=VALUE in lower case)");
  {  // the value changes: what a reader used before no longer holds
    std::lock_guard<std::mutex> lock(impl_->usedLock);
    auto& u = impl_->used;
    u.erase(std::remove_if(u.begin(), u.end(), [&](const Impl::Used& e) { return e.section == section && e.key == key; }),
            u.end());
  }
  if (!hasSection(section)) impl_->sectionOrder.push_back(section);
  if (!has(section, key)) impl_->keyOrder.push_back({section, key, 0});
  impl_->store.write(section, key, trim(value));
}

ConfigSection Config::section(const std::string& name) const { return ConfigSection(*this, name); }

Config Config::effective() const {
  Config out;
  out.impl_->source = source() + " (effective settings)";
  std::lock_guard<std::mutex> lock(impl_->usedLock);
  for (const auto& u : impl_->used) out.set(u.section, u.key, u.value);
  return out;
}

std::string Config::toText(const std::vector<std::string>& header) const {
  std::string o;
  for (const auto& h : header) o += "; " + h + "\n";
  for (const auto& sec : sections()) {
    o += (o.empty() ? "[" : "\n[") + sec + "]\n";
    for (const auto& k : keys(sec)) o += k + " = " + value(sec, k) + "\n";
  }
  return o;
}

void Config::rejectUnknownSections(const std::vector<std::string>& names,
                                   const std::vector<std::string>& prefixes) const {
  for (const auto& s : impl_->sectionOrder) {
    if (std::find(names.begin(), names.end(), s) != names.end()) continue;
    const bool prefixed = std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& p) {
      return s.size() > p.size() && s.compare(0, p.size(), p) == 0;
    });
    if (prefixed) continue;
    std::vector<std::string> known = names;
    for (const auto& p : prefixes) known.push_back(p + "NAME");
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    std::string hint = didYouMeanHint(s, names);
    if (hint.empty()) {
      // A typo of a prefix, e.g. [obstacel.a]: compare the part before the first dot.
      const auto dot = s.find('.');
      if (dot != std::string::npos) {
        std::vector<std::string> bare;
        for (const auto& p : prefixes) bare.push_back(p.substr(0, p.size() - 1));
        const std::string m = closestMatch(s.substr(0, dot), bare);
        if (!m.empty()) hint = " (did you mean '" + m + s.substr(dot) + "'?)";
      }
    }
    throw Error(source() + ": [" + s + "]: unknown section" + hint + " (expected one of " + list + ")");
  }
}

void Config::fail(const std::string& section, const std::string& key, const std::string& message) const {
  std::string where = source() + ": [" + section + "]";
  if (!key.empty()) where += " " + key;
  for (const auto& k : impl_->keyOrder)
    if (k.section == section && k.key == key && k.line > 0)
      throw Error(where + ": " + message + " (line " + std::to_string(k.line) + ")");
  throw Error(where + ": " + message);
}

// ---------------------------------------------------------------------------------------------------

bool ConfigSection::has(const std::string& key) const { return cfg_.has(name_, key); }

void ConfigSection::fail(const std::string& key, const std::string& message) const {
  cfg_.fail(name_, key, message);
}

void ConfigSection::checkRule(const std::string& key, double v, const NumberRule& rule) const {
  if (rule.positive && !(v > 0)) fail(key, formatNumber(v) + " is not allowed (expected a value > 0)");
  if (rule.min && v < *rule.min)
    fail(key, formatNumber(v) + " is too small (expected >= " + formatNumber(*rule.min) + ")");
  if (rule.max && v > *rule.max)
    fail(key, formatNumber(v) + " is too large (expected <= " + formatNumber(*rule.max) + ")");
}

void ConfigSection::used(const std::string& key, const std::string& value) const {
  Config::Impl& im = *cfg_.impl_;
  std::lock_guard<std::mutex> lock(im.usedLock);
  for (auto& u : im.used)
    if (u.section == name_ && u.key == key) {
      u.value = value;  // read again (a later reader's value is the one that holds)
      return;
    }
  im.used.push_back({name_, key, value});
}

namespace {
std::string joinExact(const std::vector<double>& values) {
  std::string o;
  for (double v : values) o += (o.empty() ? "" : " ") + formatNumberExact(v);
  return o;
}
}  // namespace

double ConfigSection::number(const std::string& key, double def, const NumberRule& rule) {
  read_.push_back(key);
  const double v = has(key) ? requiredNumber(key, rule) : def;
  used(key, formatNumberExact(v));
  return v;
}

double ConfigSection::requiredNumber(const std::string& key, const NumberRule& rule) {
  return requiredNumbers(key, 1, 1, "a number", rule)[0];
}

long long ConfigSection::integer(const std::string& key, long long def, long long min, long long max) {
  read_.push_back(key);
  if (!has(key)) {
    used(key, std::to_string(def));
    return def;
  }
  const std::string raw = cfg_.value(name_, key);
  const auto v = parseInteger(raw);
  if (!v) fail(key, "'" + raw + "' is not an integer (expected a whole number)");
  if (*v < min || *v > max)
    fail(key, std::to_string(*v) + " is out of range (expected " + std::to_string(min) + " to " +
                  std::to_string(max) + ")");
  used(key, std::to_string(*v));
  return *v;
}

bool ConfigSection::flag(const std::string& key, bool def) {
  read_.push_back(key);
  bool v = def;
  if (has(key)) {
    const std::string raw = cfg_.value(name_, key);
    if (raw == "true" || raw == "1" || raw == "yes") v = true;
    else if (raw == "false" || raw == "0" || raw == "no") v = false;
    else fail(key, "'" + raw + "' is not a boolean (expected true or false)");
  }
  used(key, v ? "true" : "false");
  return v;
}

std::string ConfigSection::text(const std::string& key, const std::string& def) {
  read_.push_back(key);
  const std::string v = has(key) ? cfg_.value(name_, key) : def;
  used(key, v);
  return v;
}

void ConfigSection::accept(const std::string& key) { read_.push_back(key); }

std::string ConfigSection::choice(const std::string& key, const std::string& def,
                                  const std::vector<std::string>& options) {
  const std::string v = text(key, def);
  if (std::find(options.begin(), options.end(), v) != options.end()) return v;
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "" : " | ") + o;
  fail(key, "'" + v + "' is not a valid choice" + didYouMeanHint(v, options) + " (expected " + list + ")");
}

std::vector<double> ConfigSection::numbers(const std::string& key, const std::vector<double>& def,
                                           std::size_t minCount, std::size_t maxCount,
                                           const std::string& meaning, const NumberRule& rule) {
  read_.push_back(key);
  const std::vector<double> v =
      has(key) ? parseNumbers(key, cfg_.value(name_, key), minCount, maxCount, meaning, rule) : def;
  used(key, joinExact(v));
  return v;
}

std::vector<double> ConfigSection::requiredNumbers(const std::string& key, std::size_t minCount,
                                                   std::size_t maxCount, const std::string& meaning,
                                                   const NumberRule& rule) {
  read_.push_back(key);
  if (!has(key)) {
    // A misspelt required key is better reported as the typo it is.
    for (const auto& k : cfg_.keys(name_))
      if (std::find(read_.begin(), read_.end(), k) == read_.end() && closestMatch(k, {key}) == key)
        fail(k, "unknown key (did you mean '" + key + "'?)");
    fail(key, "missing (required: " + meaning + ")");
  }
  const std::vector<double> v = parseNumbers(key, cfg_.value(name_, key), minCount, maxCount, meaning, rule);
  used(key, joinExact(v));
  return v;
}

std::vector<double> ConfigSection::parseNumbers(const std::string& key, const std::string& raw,
                                                std::size_t minCount, std::size_t maxCount,
                                                const std::string& meaning,
                                                const NumberRule& rule) const {
  const auto fields = splitFields(raw);
  std::string expected;
  if (minCount == maxCount)
    expected = std::to_string(minCount) + (minCount == 1 ? " number" : " numbers");
  else if (maxCount == std::size_t(-1))
    expected = "at least " + std::to_string(minCount) + " numbers";
  else
    expected = std::to_string(minCount) + " to " + std::to_string(maxCount) + " numbers";
  if (fields.size() < minCount || fields.size() > maxCount)
    fail(key, "got " + std::to_string(fields.size()) + " value(s) '" + raw + "' (expected " +
                  expected + ": " + meaning + ")");
  std::vector<double> out;
  for (const auto& f : fields) {
    const auto v = parseDouble(f);
    if (!v) fail(key, "'" + f + "' is not a number (expected " + expected + ": " + meaning + ")");
    checkRule(key, *v, rule);
    out.push_back(*v);
  }
  return out;
}

void ConfigSection::rejectUnreadKeys() const {
  for (const auto& k : cfg_.keys(name_)) {
    if (std::find(read_.begin(), read_.end(), k) != read_.end()) continue;
    std::vector<std::string> known = read_;
    std::sort(known.begin(), known.end());
    known.erase(std::unique(known.begin(), known.end()), known.end());
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    fail(k, "unknown key" + didYouMeanHint(k, known) + " (expected one of: " + list + ")");
  }
}

}  // namespace lightnav
