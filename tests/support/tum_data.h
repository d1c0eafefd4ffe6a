#pragma once
// The real TUM RGB-D recordings some tests read (LIGHTNAV_SHARED_DATA_DIR, set by lightnav_add_test),
// and the skip a test takes when they are not on this machine. Header-only, on every test's include path.
#include <sys/stat.h>

#include <string>

namespace lightnav::test {

// The folder of TUM sequence `name`, e.g. "tum_fr1_rpy_head120".
inline std::string tumFolder(const std::string& name) { return std::string(LIGHTNAV_SHARED_DATA_DIR) + "/" + name; }

inline bool isFolder(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace lightnav::test

// In a TEST body: skip with a message naming `dir` when that TUM folder is absent.
#define LIGHTNAV_SKIP_WITHOUT_TUM(dir) \
  if (!::lightnav::test::isFolder(dir)) GTEST_SKIP() << "TUM data not found at " << (dir) << " (../shared/data is not available here)"
