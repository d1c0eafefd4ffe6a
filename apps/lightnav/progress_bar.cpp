#include "progress_bar.h"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace lightnav::cli {

ProgressBar::ProgressBar(std::size_t total)
    : total_(total), enabled_(::isatty(2) && std::getenv("CI") == nullptr) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::update(std::size_t done, const std::string& label) {
  if (!enabled_ || total_ == 0) return;
  const int width = 30;
  const int filled = int(double(done) / double(total_) * width);
  std::string bar(std::size_t(filled), '=');
  bar.resize(width, ' ');
  std::fprintf(stderr, "\r[%s] %zu/%zu %-40.40s", bar.c_str(), done, total_, label.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace lightnav::cli
