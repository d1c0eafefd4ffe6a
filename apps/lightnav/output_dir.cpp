#include "output_dir.h"

#include <sys/stat.h>
#include <unistd.h>

#include "lightnav/common/error.h"

namespace lightnav::cli {

void checkOutputDirUsable(const std::string& dir) {
  struct stat st {};
  std::string probe = dir;
  while (!probe.empty() && ::stat(probe.c_str(), &st) != 0) {
    const auto slash = probe.find_last_of('/');
    probe = slash == std::string::npos ? "" : probe.substr(0, slash);
  }
  if (probe.empty()) probe = ".";
  if (::stat(probe.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw Error("--out " + dir + ": '" + probe + "' exists and is not a directory");
  if (::access(probe.c_str(), W_OK) != 0) throw Error("--out " + dir + ": '" + probe + "' is not writable");
}

}  // namespace lightnav::cli
