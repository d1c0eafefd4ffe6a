#include "png_decoder.h"

#include <libdeflate.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>

namespace lightnav::vslam {
namespace {

constexpr char kSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};

std::uint32_t bigEndian32(const std::string& b, std::size_t i) {
  const auto u8 = [&](std::size_t k) { return std::uint32_t(static_cast<unsigned char>(b[k])); };
  return u8(i) << 24 | u8(i + 1) << 16 | u8(i + 2) << 8 | u8(i + 3);
}

// What decoding needs from the chunk chain.
struct PngLayout {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = 0, interlace = 0;
  bool only_plain_chunks = true;  // no chunk that changes the pixels (gAMA, sRGB, iCCP, tRNS, PLTE, ...)
  std::vector<std::uint8_t>* idat = nullptr;  // the concatenated compressed image data (in scratch())
};

// Buffers of this thread reused from frame to frame (as the file buffers in tum_reader.cpp).
struct Scratch {
  std::vector<std::uint8_t> idat, raw, zeros;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Ancillary chunks that carry no pixel transformation: text, time, physical size.
bool isPlainChunk(const std::string& type) {
  return type == "IDAT" || type == "IHDR" || type == "IEND" || type == "tEXt" || type == "zTXt" ||
         type == "iTXt" || type == "tIME" || type == "pHYs";
}

// The chain is known sound (render::imageFileProblem), so lengths stay inside `b`.
PngLayout layoutOf(const std::string& b) {
  PngLayout l;
  l.idat = &scratch().idat;
  l.idat->clear();
  for (std::size_t pos = 8; pos + 12 <= b.size();) {
    const std::uint32_t len = bigEndian32(b, pos);
    const std::string type = b.substr(pos + 4, 4);
    const std::size_t data = pos + 8;
    if (type == "IHDR" && len >= 13) {
      l.width = bigEndian32(b, data);
      l.height = bigEndian32(b, data + 4);
      l.bit_depth = static_cast<unsigned char>(b[data + 8]);
      l.colour_type = static_cast<unsigned char>(b[data + 9]);
      l.interlace = static_cast<unsigned char>(b[data + 12]);
    } else if (type == "IDAT") {
      l.idat->insert(l.idat->end(), b.begin() + std::ptrdiff_t(data), b.begin() + std::ptrdiff_t(data + len));
    } else if (type == "IEND") {
      break;
    }
    if (!isPlainChunk(type)) l.only_plain_chunks = false;
    pos = data + len + 4;
  }
  return l;
}

std::uint8_t paeth(std::uint8_t a, std::uint8_t b, std::uint8_t c) {
  const int p = int(a) + int(b) - int(c);
  const int pa = std::abs(p - int(a)), pb = std::abs(p - int(b)), pc = std::abs(p - int(c));
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// Reverses one row's filter in place (PNG spec section 9), Sub (1) excepted: unpack() undoes that
// one as it converts the row. `row` holds rowBytes bytes, `prior` the unfiltered row above (zeros for
// the first). Returns false for a filter type the format does not have.
bool unfilterRow(int filter, std::uint8_t* row, const std::uint8_t* prior, std::size_t rowBytes, std::size_t bpp) {
  switch (filter) {
    case 0:
      return true;
    case 2:
      for (std::size_t i = 0; i < rowBytes; ++i) row[i] = std::uint8_t(row[i] + prior[i]);
      return true;
    case 3:
      for (std::size_t i = 0; i < bpp; ++i) row[i] = std::uint8_t(row[i] + (prior[i] >> 1));
      for (std::size_t i = bpp; i < rowBytes; ++i) row[i] = std::uint8_t(row[i] + ((int(row[i - bpp]) + prior[i]) >> 1));
      return true;
    case 4:
      for (std::size_t i = 0; i < bpp; ++i) row[i] = std::uint8_t(row[i] + prior[i]);  // paeth(0, b, 0) = b
      for (std::size_t i = bpp; i < rowBytes; ++i)
        row[i] = std::uint8_t(row[i] + paeth(row[i - bpp], prior[i], prior[i - bpp]));
      return true;
    default:
      return false;
  }
}

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

PngDecodeResult damaged(const std::string& what) {
  return {PngDecodeResult::Status::Damaged, "damaged PNG (" + what + ")"};
}

// "" when the header's size can be what the image data holds. Deflate expands at most 1032:1, so a
// header declaring more than that is damage, found before any allocation of its size.
std::string declaredSizeProblem(const PngLayout& l, std::size_t bpp) {
  const std::string size = std::to_string(l.width) + "x" + std::to_string(l.height);
  if (l.width == 0 || l.height == 0) return "image size " + size;
  if ((double(l.width) * double(bpp) + 1.0) * l.height > 1032.0 * double(l.idat->size()) + 1024.0)
    return "image data too short for a " + size + " image";
  return "";
}

// Inflates and unfilters the image data of `l` (Bpp bytes per pixel; the size checked by
// declaredSizeProblem) into `out`, row-major, pixel x of a row being pixelOf(its Bpp unfiltered bytes).
// Sub rows (all of a Kinect colour or depth PNG) are unfiltered and converted in one pass with the
// running sums in registers: the byte-wise row[i] += row[i - Bpp] waits on its own store at every byte.
template <std::size_t Bpp, typename Pixel, typename PixelOf>
PngDecodeResult unpack(const PngLayout& l, Pixel* out, PixelOf pixelOf) {
  const std::size_t rowBytes = std::size_t(l.width) * Bpp, stride = rowBytes + 1;
  std::vector<std::uint8_t>& raw = scratch().raw;
  raw.resize(stride * l.height);
  std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> inflater(libdeflate_alloc_decompressor());
  if (!inflater) throw std::bad_alloc();
  // Exactly the size the header implies: shorter or longer data is damage.
  if (libdeflate_zlib_decompress(inflater.get(), l.idat->data(), l.idat->size(), raw.data(), raw.size(), nullptr) !=
      LIBDEFLATE_SUCCESS)
    return damaged("bad compressed image data");
  std::vector<std::uint8_t>& zeros = scratch().zeros;
  zeros.assign(rowBytes, 0);
  const std::uint8_t* prior = zeros.data();
  for (std::uint32_t r = 0; r < l.height; ++r, out += l.width) {
    std::uint8_t* row = raw.data() + std::size_t(r) * stride;
    const int filter = *row++;
    if (filter == 1) {
      std::uint8_t sum[Bpp] = {};
      for (std::uint32_t x = 0; x < l.width; ++x) {
        for (std::size_t c = 0; c < Bpp; ++c) row[x * Bpp + c] = sum[c] = std::uint8_t(sum[c] + row[x * Bpp + c]);
        out[x] = pixelOf(sum);
      }
    } else {
      if (!unfilterRow(filter, row, prior, rowBytes, Bpp)) return damaged("unknown row filter " + std::to_string(filter));
      for (std::uint32_t x = 0; x < l.width; ++x) out[x] = pixelOf(row + x * Bpp);
    }
    prior = row;
  }
  return {PngDecodeResult::Status::Decoded, ""};
}

// Checks the declared size, sizes `out` to width * height pixels and unpacks the image into it;
// width and height are set once the image is decoded.
template <std::size_t Bpp, typename Pixel, typename PixelOf>
PngDecodeResult decodeInto(const PngLayout& l, std::vector<Pixel>& out, int& width, int& height, PixelOf pixelOf) {
  if (const std::string problem = declaredSizeProblem(l, Bpp); !problem.empty()) return damaged(problem);
  out.resize(std::size_t(l.width) * l.height);
  const PngDecodeResult result = unpack<Bpp>(l, out.data(), pixelOf);
  if (result.status != PngDecodeResult::Status::Decoded) return result;
  width = int(l.width);
  height = int(l.height);
  return result;
}

bool plainNonInterlaced(const PngLayout& l) { return l.only_plain_chunks && l.interlace == 0; }

}  // namespace

bool isPng(const std::string& bytes) { return bytes.size() >= 8 && std::memcmp(bytes.data(), kSignature, 8) == 0; }

PngDecodeResult decodePngGrey8(const std::string& bytes, int& width, int& height, std::vector<std::uint8_t>& grey) {
  const PngLayout l = layoutOf(bytes);
  if (!plainNonInterlaced(l) || l.bit_depth != 8 || (l.colour_type != 0 && l.colour_type != 2)) return {};
  if (l.colour_type == 0) return decodeInto<1>(l, grey, width, height, [](const std::uint8_t* p) { return p[0]; });
  return decodeInto<3>(l, grey, width, height, [](const std::uint8_t* p) {
    // libpng's png_set_rgb_to_gray(png, 1, 0.299, 0.587), as OpenCV's IMREAD_GRAYSCALE asks for it: the
    // weights in 1/32768 (red 0.299 and green 0.587 truncated, blue the rest). They sum to 32768, so a
    // grey pixel keeps its value (libpng's special case) without a branch.
    constexpr std::uint32_t kRed = 9797, kGreen = 19234, kBlue = 32768 - kRed - kGreen;
    return std::uint8_t((kRed * p[0] + kGreen * p[1] + kBlue * p[2]) >> 15);
  });
}

PngDecodeResult decodePngGrey16(const std::string& bytes, int& width, int& height, std::vector<std::uint16_t>& values) {
  const PngLayout l = layoutOf(bytes);
  if (!plainNonInterlaced(l) || l.bit_depth != 16 || l.colour_type != 0) return {};
  return decodeInto<2>(l, values, width, height,
                       [](const std::uint8_t* p) { return std::uint16_t(p[0] << 8 | p[1]); });  // PNG is big-endian
}

}  // namespace lightnav::vslam
