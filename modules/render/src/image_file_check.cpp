#include "lightnav/render/image_file_check.h"

#include <libdeflate.h>

#include <cstdint>
#include <cstring>

namespace lightnav::render {
namespace {

std::uint32_t bigEndian32(const std::string& b, std::size_t at) {
  return std::uint32_t(static_cast<unsigned char>(b[at])) << 24 | std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16 |
         std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8 | std::uint32_t(static_cast<unsigned char>(b[at + 3]));
}

std::string pngProblem(const std::string& b) {
  bool first = true;
  for (std::size_t pos = 8;;) {
    if (pos + 12 > b.size()) return "truncated PNG (no IEND chunk)";
    const std::uint32_t len = bigEndian32(b, pos);
    if (len > b.size() - pos - 12) return "truncated PNG (a chunk runs past the end of the file)";
    const std::string type = b.substr(pos + 4, 4);
    if (first && type != "IHDR") return "damaged PNG (no IHDR chunk first)";
    first = false;
    const std::size_t crcAt = pos + 8 + len;
    // libdeflate's CRC: this check reads every byte of every TUM frame, a hot path.
    if (libdeflate_crc32(0, b.data() + pos + 4, len + 4) != bigEndian32(b, crcAt))
      return "damaged PNG (CRC error in chunk " + type + ")";
    if (type == "IEND") return "";
    pos = crcAt + 4;
  }
}

}  // namespace

std::string imageFileProblem(const std::string& b) {
  static const char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0) return pngProblem(b);
  if (b.size() >= 2 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8) {
    std::size_t end = b.size();
    while (end > 2 && (b[end - 1] == 0 || b[end - 1] == '\n' || b[end - 1] == '\r')) --end;  // padding
    if (end < 4 || static_cast<unsigned char>(b[end - 2]) != 0xFF || static_cast<unsigned char>(b[end - 1]) != 0xD9)
      return "truncated JPEG (no end-of-image marker)";
    return "";
  }
  return b.empty() ? "empty file" : "not a PNG or JPEG file";
}

}  // namespace lightnav::render
