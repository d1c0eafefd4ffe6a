#pragma once
// A flat JSON object writer with keys kept in insertion order, numbers formatted reproducibly
// (formatNumber) and NaN/inf written as null, so the same run gives the same bytes.
#include <string>
#include <utility>
#include <vector>

namespace lightnav {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, int value);
  JsonObject& add(const std::string& key, long long value);
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  std::string str() const;  // pretty-printed, one key per line, trailing newline
  const std::vector<std::pair<std::string, std::string>>& fields() const { return fields_; }  // key -> JSON literal

 private:
  std::vector<std::pair<std::string, std::string>> fields_;  // key -> JSON literal
};

std::string jsonQuote(const std::string& s);

}  // namespace lightnav
