// libFuzzer target: the MRPT rawlog reader (render::RawlogReader, both rawlog formats, gzip or plain)
// and what lightnav track makes of its observations (vslam::RawlogFrames: frameFromObservation,
// the camera of the first frame, ground-truth poses), on arbitrary bytes written to a scratch file.
// lightnav::Error is the expected rejection; anything else (another exception, a crash, a sanitizer
// report, a leak) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "lightnav/common/error.h"
#include "lightnav/vslam/render_frames.h"

using namespace lightnav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::ScratchDir::path() + "/fuzz.rawlog";
  fuzz::writeFile(path, reinterpret_cast<const char*>(data), size);
  try {
    vslam::RawlogFrames frames(path);
    vslam::RgbdInput frame;
    vslam::RgbdCamera camera;
    for (int i = 0; i < 64 && frames.next(frame, camera); ++i) {
    }
    (void)frames.groundTruth();
  } catch (const Error&) {
  }
  return 0;
}
