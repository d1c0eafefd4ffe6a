// libFuzzer target: the MRPT rawlog reader (render::RawlogReader, both rawlog formats, gzip or plain)
// and what lightnav track makes of its observations (vslam::RawlogFrames: frameFromObservation,
// the camera of the first frame, ground-truth poses), on arbitrary bytes written to a scratch file.
// lightnav::Error is the expected rejection; anything else (another exception, a crash, a sanitizer
// report, a leak) is a bug.
//
// Two kinds of input are skipped, known MRPT 2.5 defects that stop the process before lightnav sees
// anything (tests/fuzz/known_mrpt_crashes/, docs/RELIABILITY.md "Bugs found"; MRPT's own
// rawlog-edit --info fails the same way). Remove the skips once MRPT is fixed:
// - inputs naming mrpt::obs::CActionRobotMovement2D or mrpt::obs::CActionCollection: a damaged
//   odometry action without its pose PDF, or an action collection holding a null action, makes MRPT
//   read through a null pointer (SIGSEGV);
// - an mrpt::img::CImage in a serialisation version other than 9 (the one MRPT 2.5 writes), whose
//   JPEG data MRPT decodes with libjpeg's default error handler, which calls exit() on damage. JPEG
//   data in version 9 images goes through jpeg_error_handler.cpp instead (it throws, see there).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "allocation_cap.h"
#include "fuzz_support.h"
#include "lightnav/common/error.h"
#include "lightnav/vslam/render_frames.h"

using namespace lightnav;

namespace {

bool knownMrptCrash(const std::uint8_t* data, std::size_t size) {
  static const char kAction[] = "CActionRobotMovement2D", kActions[] = "CActionCollection",
                    kImage[] = "mrpt::img::CImage";
  if (::memmem(data, size, kAction, sizeof kAction - 1) || ::memmem(data, size, kActions, sizeof kActions - 1))
    return true;
  const std::uint8_t* end = data + size;
  for (const std::uint8_t* p = data; p < end;) {
    const void* hit = ::memmem(p, std::size_t(end - p), kImage, sizeof kImage - 1);
    if (!hit) break;
    const std::uint8_t* version = static_cast<const std::uint8_t*>(hit) + sizeof kImage - 1;
    if (version < end && *version != 9) return true;
    p = version;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::startInputBudget();  // the budget counts what this input allocates, not what MRPT kept
  if (knownMrptCrash(data, size)) return 0;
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
