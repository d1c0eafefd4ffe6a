#include "tum_args.h"

#include "lightnav/common/error.h"

namespace lightnav::cli {

std::string baseName(std::string p) {
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  const auto s = p.rfind('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}

std::string cameraFromFolderName(const std::string& dir) {
  const std::string b = baseName(dir);
  for (const char* n : {"1", "2", "3"}) {
    if (b.find(std::string("freiburg") + n) != std::string::npos || b.find(std::string("fr") + n) != std::string::npos)
      return std::string("fr") + n;
  }
  return "";
}

vslam::RgbdCamera tumCameraFor(const std::string& command, const std::string& dir, const std::string& cameraArg) {
  const std::string name = cameraArg.empty() ? cameraFromFolderName(dir) : cameraArg;
  if (name.empty())
    throw Error(command + ": " + dir + ": cannot tell the camera from the folder name (expected --camera fr1|fr2|fr3|FILE.ini)");
  return vslam::cameraFromArgument(name);
}

}  // namespace lightnav::cli
