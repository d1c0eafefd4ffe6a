// libFuzzer target: the atlas loader (vslam::Atlas::load) on arbitrary bytes as DIR/atlas.bin, then
// what a loaded atlas offers its users (counts, poses, points, the reprojection cost, saving it
// again). The first input byte picks the mode: even, the rest is the file as it is; odd, the rest is
// a payload that gets a valid header (magic, version, CRC-32, length) so that mutations reach the
// parser behind the checksum. lightnav::Error is the expected rejection of a damaged file; any other
// exception, a crash, a leak or a sanitizer report is a bug.
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_support.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/vslam/atlas.h"

namespace {

// The 24-byte header of docs/tracker.md's atlas format around `payload`.
std::string withValidHeader(const std::string& payload) {
  std::string h("LNATLAS", 8);  // magic, NUL-terminated
  const std::uint32_t version = lightnav::vslam::Atlas::kFormatVersion;
  const std::uint32_t crc = std::uint32_t(
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(payload.data()), uInt(payload.size())));
  const std::uint64_t length = payload.size();
  h.append(reinterpret_cast<const char*>(&version), 4);
  h.append(reinterpret_cast<const char*>(&crc), 4);
  h.append(reinterpret_cast<const char*>(&length), 8);
  return h + payload;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string file = (data[0] & 1) ? withValidHeader(rest) : rest;
  const std::string& dir = lightnav::fuzz::ScratchDir::path();
  lightnav::fuzz::ScratchDir::clear();
  lightnav::fuzz::writeFile(lightnav::joinPath(dir, lightnav::vslam::Atlas::kFileName), file.data(), file.size());
  try {
    const lightnav::vslam::Atlas atlas = lightnav::vslam::Atlas::load(dir);
    (void)atlas.keyframeCount();
    (void)atlas.keyframePoses();
    (void)atlas.pointPositions();
    (void)atlas.pointDescriptors();
    (void)atlas.reprojectionCost();
    atlas.save(lightnav::joinPath(dir, "again"));
  } catch (const lightnav::Error&) {
  }
  return 0;
}
