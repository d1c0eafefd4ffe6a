// libFuzzer target: the TUM RGB-D folder reader (vslam::TumSequence): rgbd_assoc.txt, rgb.txt and
// depth.txt parsing and association, groundtruth.txt (vslam::parseTumTrajectory), the listed
// images' existence, and for the first frames the PNG/JPEG structure checks and decoding of load(),
// with the camera of an optional camera.ini (vslam::loadCameraFile, `lightnav track --camera FILE`).
// The input is a folder as an archive (fuzz_support.h): "@@ rgb.txt\n<bytes>\n@@ rgb/1.png\n<bytes>"
// ... written into a scratch folder. lightnav::Error is the expected rejection; anything else
// (another exception, a crash, a sanitizer report, a leak) is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_support.h"
#include "lightnav/common/error.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/trajectory.h"
#include "lightnav/vslam/tum_reader.h"

using namespace lightnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::string& dir = fuzz::ScratchDir::path();
  fuzz::ScratchDir::clear();
  for (const auto& [name, bytes] : fuzz::splitArchive(in)) {
    if (!fuzz::safeRelativeName(name)) continue;
    const auto slash = name.find('/');
    std::error_code ec;
    if (slash != std::string::npos) std::filesystem::create_directory(dir + "/" + name.substr(0, slash), ec);
    fuzz::writeFile(dir + "/" + name, bytes.data(), bytes.size());
  }
  try {
    const vslam::TumSequence seq = vslam::TumSequence::open(dir);
    // Small images (the seeds' are 16x12): other sizes are rejected by load() after decoding.
    vslam::RgbdCamera camera = vslam::tumCamera("fr3");
    camera.width = 16;
    camera.height = 12;
    if (std::filesystem::exists(dir + "/camera.ini")) camera = vslam::loadCameraFile(dir + "/camera.ini");
    for (std::size_t i = 0; i < seq.size() && i < 4; ++i) {
      try {
        (void)seq.load(i, camera);
      } catch (const Error&) {
      }
    }
  } catch (const Error&) {
  }
  return 0;
}
