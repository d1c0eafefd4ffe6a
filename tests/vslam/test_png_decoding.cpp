// TUM frames are decoded by lightnav's own PNG path (modules/vslam/src/png_decoder.h) where it can;
// what TumSequence::load returns must equal OpenCV's decoding of the same files pixel for pixel:
// every row filter of the PNG format, grey and RGB colour images, 16-bit depth, the real TUM frames,
// the variants handed on to OpenCV, and damage behind correct CRCs.
#include <gtest/gtest.h>
#include <zlib.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "lightnav/common/error.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/tum_reader.h"

using namespace lightnav;
using namespace lightnav::vslam;

namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(char((v >> s) & 0xFF));
}
void chunk(std::string& out, const std::string& type, const std::string& data) {
  put32(out, std::uint32_t(data.size()));
  const std::string body = type + data;
  out += body;
  put32(out, std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

int paethPredictor(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// An independent PNG writer: `pixels` holds height rows of width * bpp bytes (16-bit samples
// big-endian); row r is filtered with filter type r % 5, so every filter of the format appears.
// `extraChunk` (type + data) goes before the image data when given.
std::string encodePng(int width, int height, int bitDepth, int colourType, const std::vector<std::uint8_t>& pixels,
                      const std::string& extraChunk = "") {
  const int bpp = (colourType == 2 ? 3 : 1) * bitDepth / 8;
  const std::size_t rowBytes = std::size_t(width) * bpp;
  std::string filtered;
  for (int r = 0; r < height; ++r) {
    const int filter = r % 5;
    filtered.push_back(char(filter));
    const std::uint8_t* row = pixels.data() + std::size_t(r) * rowBytes;
    const std::uint8_t* up = r > 0 ? row - rowBytes : nullptr;
    for (std::size_t i = 0; i < rowBytes; ++i) {
      const int a = i >= std::size_t(bpp) ? row[i - bpp] : 0, b = up ? up[i] : 0,
                c = up && i >= std::size_t(bpp) ? up[i - bpp] : 0;
      const int predicted = filter == 0 ? 0 : filter == 1 ? a : filter == 2 ? b : filter == 3 ? (a + b) / 2 : paethPredictor(a, b, c);
      filtered.push_back(char(std::uint8_t(row[i] - predicted)));
    }
  }
  uLongf packedSize = compressBound(uLong(filtered.size()));
  std::string packed(packedSize, '\0');
  compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(filtered.data()),
            uLong(filtered.size()), 6);
  packed.resize(packedSize);
  std::string png("\x89PNG\r\n\x1a\n", 8), header;
  put32(header, std::uint32_t(width));
  put32(header, std::uint32_t(height));
  header += std::string{char(bitDepth), char(colourType), 0, 0, 0};
  chunk(png, "IHDR", header);
  if (!extraChunk.empty()) chunk(png, extraChunk.substr(0, 4), extraChunk.substr(4));
  chunk(png, "IDAT", packed);
  chunk(png, "IEND", "");
  return png;
}

// Noise, flat runs and gradients: content on which each filter's arithmetic wraps and carries.
std::vector<std::uint8_t> testPixels(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = i % 97 < 40 ? std::uint8_t(rng()) : i % 97 < 70 ? std::uint8_t(i / 7) : 200;
  return p;
}

struct Folder {
  std::string dir;
  explicit Folder(const std::string& name) : dir("/tmp/lightnav_png_" + std::to_string(::getpid()) + "_" + name) {
    std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
    std::ofstream(dir + "/rgbd_assoc.txt") << "1.0 rgb.png 1.0 depth.png\n";
  }
  ~Folder() { std::system(("rm -rf '" + dir + "'").c_str()); }
  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
  }
  RgbdInput load(int width, int height) const {
    RgbdCamera camera = tumCamera("fr3");
    camera.width = width;
    camera.height = height;
    return TumSequence::open(dir).load(0, camera);
  }
};

cv::Mat openCvDecoding(const std::string& path, int flags) { return cv::imread(path, flags); }

void expectEqualGrey(const RgbdInput& in, const cv::Mat& reference) {
  ASSERT_EQ(reference.type(), CV_8UC1);
  ASSERT_EQ(in.width, reference.cols);
  ASSERT_EQ(in.height, reference.rows);
  int differing = 0;
  for (int r = 0; r < reference.rows; ++r)
    for (int c = 0; c < reference.cols; ++c) differing += in.gray[std::size_t(r) * in.width + c] != reference.at<std::uint8_t>(r, c);
  EXPECT_EQ(differing, 0);
}

void expectEqualDepth(const RgbdInput& in, const cv::Mat& reference) {
  ASSERT_EQ(reference.type(), CV_16UC1);
  int differing = 0;
  for (int r = 0; r < reference.rows; ++r)
    for (int c = 0; c < reference.cols; ++c) differing += in.depth[std::size_t(r) * in.width + c] != reference.at<std::uint16_t>(r, c);
  EXPECT_EQ(differing, 0);
}

std::string errorOf(const Folder& f, int width, int height) {
  try {
    f.load(width, height);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

constexpr int kW = 61, kH = 23;  // odd sizes: no row is a multiple of any vector width

}  // namespace

TEST(PngDecoding, EveryRowFilterOfRgbAndDepthEqualsOpenCv) {
  Folder f("filters");
  f.write("rgb.png", encodePng(kW, kH, 8, 2, testPixels(std::size_t(kW) * kH * 3, 1)));
  f.write("depth.png", encodePng(kW, kH, 16, 0, testPixels(std::size_t(kW) * kH * 2, 2)));
  const RgbdInput in = f.load(kW, kH);
  expectEqualGrey(in, openCvDecoding(f.dir + "/rgb.png", cv::IMREAD_GRAYSCALE));
  expectEqualDepth(in, openCvDecoding(f.dir + "/depth.png", cv::IMREAD_UNCHANGED));
}

TEST(PngDecoding, GreyColourImagesAndOpenCvsOwnFilesAgree) {
  Folder f("grey");
  f.write("rgb.png", encodePng(kW, kH, 8, 0, testPixels(std::size_t(kW) * kH, 3)));
  f.write("depth.png", encodePng(kW, kH, 16, 0, testPixels(std::size_t(kW) * kH * 2, 4)));
  expectEqualGrey(f.load(kW, kH), openCvDecoding(f.dir + "/rgb.png", cv::IMREAD_GRAYSCALE));
  // Files written by libpng (OpenCV's encoder chooses the filters), at two compression levels.
  for (int level : {1, 9}) {
    cv::Mat rgb(kH, kW, CV_8UC3), depth(kH, kW, CV_16UC1);
    cv::randu(rgb, 0, 256);
    cv::randu(depth, 0, 65536);
    ASSERT_TRUE(cv::imwrite(f.dir + "/rgb.png", rgb, {cv::IMWRITE_PNG_COMPRESSION, level}));
    ASSERT_TRUE(cv::imwrite(f.dir + "/depth.png", depth, {cv::IMWRITE_PNG_COMPRESSION, level}));
    const RgbdInput in = f.load(kW, kH);
    expectEqualGrey(in, openCvDecoding(f.dir + "/rgb.png", cv::IMREAD_GRAYSCALE));
    expectEqualDepth(in, depth);
  }
}

TEST(PngDecoding, VariantsOutsideTheFastPathStillDecode) {
  Folder f("variants");
  // A gamma chunk changes libpng's RGB-to-grey arithmetic; an RGBA image carries alpha: both go to OpenCV.
  f.write("rgb.png", encodePng(kW, kH, 8, 2, testPixels(std::size_t(kW) * kH * 3, 5), std::string("gAMA\0\0\xb1\x8f", 8)));
  f.write("depth.png", encodePng(kW, kH, 16, 0, testPixels(std::size_t(kW) * kH * 2, 6)));
  expectEqualGrey(f.load(kW, kH), openCvDecoding(f.dir + "/rgb.png", cv::IMREAD_GRAYSCALE));
  cv::Mat rgba(kH, kW, CV_8UC4);
  cv::randu(rgba, 0, 256);
  ASSERT_TRUE(cv::imwrite(f.dir + "/rgb.png", rgba));
  expectEqualGrey(f.load(kW, kH), openCvDecoding(f.dir + "/rgb.png", cv::IMREAD_GRAYSCALE));
  // An 8-bit depth image is still refused by its type.
  f.write("depth.png", encodePng(kW, kH, 8, 0, testPixels(std::size_t(kW) * kH, 7)));
  EXPECT_EQ(errorOf(f, kW, kH), f.dir + "/depth.png (rgbd_assoc.txt line 1): not a 16-bit depth image (8-bit, 1 channel)");
}

TEST(PngDecoding, DamageBehindCorrectCrcsIsOneLine) {
  Folder f("damage");
  f.write("depth.png", encodePng(kW, kH, 16, 0, testPixels(std::size_t(kW) * kH * 2, 8)));
  const std::string good = encodePng(kW, kH, 8, 2, testPixels(std::size_t(kW) * kH * 3, 9));
  // Image data that is not a zlib stream, with its CRC recomputed.
  std::string png("\x89PNG\r\n\x1a\n", 8);
  chunk(png, "IHDR", good.substr(16, 13));
  chunk(png, "IDAT", std::string(300, '\x5a'));
  chunk(png, "IEND", "");
  f.write("rgb.png", png);
  const std::string where = f.dir + "/rgb.png (rgbd_assoc.txt line 1): cannot decode the image: damaged PNG ";
  EXPECT_EQ(errorOf(f, kW, kH), where + "(bad compressed image data)");
  // A header declaring a 60000 x 60000 image over 300 bytes of data: refused before any allocation.
  std::string header;
  put32(header, 60000);
  put32(header, 60000);
  header += std::string{8, 2, 0, 0, 0};
  png.assign("\x89PNG\r\n\x1a\n", 8);
  chunk(png, "IHDR", header);
  chunk(png, "IDAT", std::string(300, '\x5a'));
  chunk(png, "IEND", "");
  f.write("rgb.png", png);
  EXPECT_EQ(errorOf(f, kW, kH), where + "(image data too short for a 60000x60000 image)");
  // A row filter type the format does not have (7), in a valid zlib stream.
  std::vector<std::uint8_t> rows(std::size_t(kW) * 3 + 1, 0);
  rows[0] = 7;
  uLongf packedSize = compressBound(uLong(rows.size()));
  std::string packed(packedSize, '\0');
  compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize, rows.data(), uLong(rows.size()), 6);
  packed.resize(packedSize);
  header.clear();
  put32(header, kW);
  put32(header, 1);
  header += std::string{8, 2, 0, 0, 0};
  png.assign("\x89PNG\r\n\x1a\n", 8);
  chunk(png, "IHDR", header);
  chunk(png, "IDAT", packed);
  chunk(png, "IEND", "");
  f.write("rgb.png", png);
  EXPECT_EQ(errorOf(f, kW, 1), where + "(unknown row filter 7)");
}

TEST(PngDecoding, RealTumFramesEqualOpenCv) {
  const std::string tum = std::string(LIGHTNAV_SHARED_DATA_DIR) + "/tum_fr1_rpy_head120";
  if (::access((tum + "/rgbd_assoc.txt").c_str(), R_OK) != 0)
    GTEST_SKIP() << "TUM data not found at " << tum << " (../shared/data is not available here)";
  const TumSequence s = TumSequence::open(tum);
  const RgbdCamera camera = tumCamera("fr3");
  for (std::size_t i = 0; i < s.size(); i += 7) {
    SCOPED_TRACE(s.frames()[i].rgb_path);
    const RgbdInput in = s.load(i, camera);
    expectEqualGrey(in, openCvDecoding(s.frames()[i].rgb_path, cv::IMREAD_GRAYSCALE));
    expectEqualDepth(in, openCvDecoding(s.frames()[i].depth_path, cv::IMREAD_UNCHANGED));
  }
}
