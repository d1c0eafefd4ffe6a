#pragma once
// The TUM camera of a sequence folder, as `track --tum` and `import-tum` pick it.
#include <string>

#include "lightnav/vslam/camera.h"

namespace lightnav::cli {

// The last component of a path (trailing slashes ignored).
std::string baseName(std::string path);

// fr1 / fr2 / fr3 from a TUM folder name ("rgbd_dataset_freiburg1_xyz", "tum_fr1_rpy_head120"), or "".
std::string cameraFromFolderName(const std::string& dir);

// --camera's value (fr1|fr2|fr3|FILE.ini), else the folder name's camera. Throws Error naming
// `command` and the folder when neither tells the camera.
vslam::RgbdCamera tumCameraFor(const std::string& command, const std::string& dir, const std::string& cameraArg);

}  // namespace lightnav::cli
