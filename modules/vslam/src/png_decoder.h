#pragma once
// PNG reading for TUM frames: the structural check every PNG gets, and a fast decoder for the two
// variants TUM RGB-D sequences consist of.
//
// Why a decoder of our own: libpng (through cv::imdecode) inflates with zlib, and decoding a frame's
// colour and depth PNGs took 9 ms, more than half of a tracked frame. libdeflate inflates a whole
// buffer 2-3x faster. The fast path covers non-interlaced 8-bit RGB or grey to 8-bit grey (with
// libpng's RGB-to-grey weights, so the pixels equal OpenCV's IMREAD_GRAYSCALE) and 16-bit grey to
// uint16; every other PNG (palette, alpha, interlaced, a colour-space or transparency chunk) is
// reported Unsupported and the caller decodes it with OpenCV as before.
#include <cstdint>
#include <string>
#include <vector>

namespace lightnav::vslam {

// "" when `bytes` is a complete PNG chunk chain (signature, IHDR first, every CRC right, IEND), else
// what is wrong, e.g. "damaged PNG (CRC error in chunk IDAT)". libpng prints its complaints about
// damaged files to stderr; this check keeps them from the user.
std::string pngStructureProblem(const std::string& bytes);

bool isPng(const std::string& bytes);

struct PngDecodeResult {
  enum class Status { Decoded, Unsupported, Damaged };
  Status status = Status::Unsupported;
  std::string problem;  // Damaged: what is wrong, e.g. "damaged PNG (bad compressed image data)"
};

// Decodes a structurally sound PNG (pngStructureProblem() == "") of 8-bit grey or RGB into `grey`
// (row-major, width * height bytes).
PngDecodeResult decodePngGrey8(const std::string& bytes, int& width, int& height, std::vector<std::uint8_t>& grey);

// Decodes a structurally sound PNG of 16-bit grey into `values` (host byte order).
PngDecodeResult decodePngGrey16(const std::string& bytes, int& width, int& height, std::vector<std::uint16_t>& values);

}  // namespace lightnav::vslam
