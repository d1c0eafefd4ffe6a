#pragma once
// PNG reading for TUM frames: a fast decoder for the two variants TUM RGB-D sequences consist of
// (the structural check every image file gets first is render/image_file_check.h).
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

bool isPng(const std::string& bytes);

struct PngDecodeResult {
  enum class Status { Decoded, Unsupported, Damaged };
  Status status = Status::Unsupported;
  std::string problem;  // Damaged: what is wrong, e.g. "damaged PNG (bad compressed image data)"
};

// Decodes a structurally sound PNG (render::imageFileProblem() == "") of 8-bit grey or RGB into `grey`
// (row-major, width * height bytes).
PngDecodeResult decodePngGrey8(const std::string& bytes, int& width, int& height, std::vector<std::uint8_t>& grey);

// Decodes a structurally sound PNG of 16-bit grey into `values` (host byte order).
PngDecodeResult decodePngGrey16(const std::string& bytes, int& width, int& height, std::vector<std::uint16_t>& values);

}  // namespace lightnav::vslam
