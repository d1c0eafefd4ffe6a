#pragma once
// A one-line progress bar on stderr, shown only on a terminal (not when stderr is redirected, not
// under CI), so logs and CI output stay clean.
#include <cstddef>
#include <string>

namespace lightnav::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::size_t total);
  ~ProgressBar();  // ends the line if one was drawn
  void update(std::size_t done, const std::string& label);

 private:
  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace lightnav::cli
