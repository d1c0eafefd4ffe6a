// TUM folders: association, ground truth, and one clear error line for every kind of malformed input.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "error_message.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/tum_reader.h"

using namespace lightnav;
using namespace lightnav::vslam;
using lightnav::test::errorMessageOf;

namespace {

std::string freshDir(const std::string& name) {
  const std::string d = "/tmp/lightnav_tum_" + std::to_string(::getpid()) + "_" + name;
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "/rgb' '" + d + "/depth'").c_str());
  return d;
}
void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void writePngs(const std::string& dir, const std::string& rgbName, const std::string& depthName, int w = 640, int h = 480) {
  cv::Mat rgb(h, w, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat depth(h, w, CV_16UC1, cv::Scalar(5000));
  cv::imwrite(dir + "/" + rgbName, rgb);
  cv::imwrite(dir + "/" + depthName, depth);
}

// A small valid folder: 3 colour and 3 depth images, offsets 1, 15 and 30 ms.
std::string validFolder(const std::string& name) {
  const std::string d = freshDir(name);
  write(d + "/rgb.txt", "# color images\n# timestamp filename\n1.000 rgb/1.png\n2.000 rgb/2.png\n3.000 rgb/3.png\n");
  write(d + "/depth.txt", "# depth maps\n1.001 depth/1.png\n2.015 depth/2.png\n3.030 depth/3.png\n");
  for (const char* n : {"1", "2", "3"}) writePngs(d, std::string("rgb/") + n + ".png", std::string("depth/") + n + ".png");
  return d;
}

}  // namespace

TEST(TumReader, AssociatesRgbAndDepthWithin20ms) {
  const std::string d = validFolder("assoc");
  const TumSequence s = TumSequence::open(d);
  EXPECT_EQ(s.association(), "rgb.txt + depth.txt");
  ASSERT_EQ(s.size(), 2u);  // the 30 ms pair is too far apart
  EXPECT_DOUBLE_EQ(s.frames()[0].t_rgb, 1.0);
  EXPECT_DOUBLE_EQ(s.frames()[0].t_depth, 1.001);
  EXPECT_DOUBLE_EQ(s.frames()[1].t_depth, 2.015);
  EXPECT_FALSE(s.hasGroundTruth());
  const RgbdInput in = s.load(1, tumCamera("fr1"));
  EXPECT_EQ(in.width, 640);
  EXPECT_EQ(in.height, 480);
  EXPECT_DOUBLE_EQ(in.timestamp, 2.0);
  EXPECT_EQ(in.depth[0], 5000);
  EXPECT_GT(in.gray[0], 0);
}

TEST(TumReader, PrefersRgbdAssocAndReadsGroundTruth) {
  const std::string d = validFolder("assocfile");
  write(d + "/rgbd_assoc.txt", "1.0 rgb/1.png 1.001 depth/1.png\n3.0 rgb/3.png 3.030 depth/3.png\n");
  write(d + "/groundtruth.txt", "# ground truth\n0.99 1 2 3 0 0 0 1\n1.01 1 2 3.1 0 0 0.7071068 0.7071068\n");
  const TumSequence s = TumSequence::open(d);
  EXPECT_EQ(s.association(), "rgbd_assoc.txt");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.frames()[1].t_depth, 3.030);
  ASSERT_EQ(s.groundTruth().size(), 2u);
  EXPECT_NEAR(s.groundTruth()[1].T_wc.translation().z(), 3.1, 1e-12);
  EXPECT_NEAR(s.groundTruth()[1].T_wc.linear()(1, 0), 1.0, 1e-6);  // 90 deg about z
}

TEST(TumReader, MissingListsNameTheFolder) {
  const std::string d = freshDir("empty");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + ": no rgbd_assoc.txt and no rgb.txt (expected a TUM RGB-D sequence folder)");
  write(d + "/rgb.txt", "1.0 rgb/1.png\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + ": no rgbd_assoc.txt and no depth.txt (expected a TUM RGB-D sequence folder)");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d + "/nope"); }), d + "/nope: not a directory (expected a TUM RGB-D sequence folder)");
}

TEST(TumReader, BadLinesNameFileAndLine) {
  const std::string d = validFolder("badline");
  write(d + "/depth.txt", "# depth\n1.001 depth/1.png\nabc depth/2.png\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + "/depth.txt:3: expected 'timestamp filename', got 'abc depth/2.png'");
  write(d + "/depth.txt", "1.001 depth/1.png extra\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + "/depth.txt:1: expected 'timestamp filename', got '1.001 depth/1.png extra'");
  write(d + "/depth.txt", "2.0 depth/2.png\n1.0 depth/1.png\n");
  EXPECT_NE(errorMessageOf([&] { TumSequence::open(d); }).find("/depth.txt:2: timestamp 1.0 is earlier"), std::string::npos);
  write(d + "/depth.txt", "1.001 depth/1.png\n");
  write(d + "/rgbd_assoc.txt", "1.0 rgb/1.png 1.001\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }),
            d + "/rgbd_assoc.txt:1: expected 't_rgb rgb_file t_depth depth_file', got '1.0 rgb/1.png 1.001'");
  std::remove((d + "/rgbd_assoc.txt").c_str());
  write(d + "/groundtruth.txt", "1.0 1 2 3 0 0 0\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + "/groundtruth.txt:1: expected 'timestamp tx ty tz qx qy qz qw', got '1.0 1 2 3 0 0 0'");
  write(d + "/groundtruth.txt", "1.0 1 2 3 0 0 0 0\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + "/groundtruth.txt:1: quaternion of norm 0 (expected a unit quaternion)");
}

TEST(TumReader, NoAssociationIsAnError) {
  const std::string d = validFolder("noassoc");
  write(d + "/depth.txt", "5.0 depth/1.png\n");
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }),
            d + ": no colour image has a depth image within 20 ms (expected a TUM RGB-D sequence)");
}

TEST(TumReader, MissingAndUnreadableImages) {
  const std::string d = validFolder("images");
  std::remove((d + "/depth/2.png").c_str());
  EXPECT_EQ(errorMessageOf([&] { TumSequence::open(d); }), d + "/depth/2.png (depth.txt line 3): no such image file");
  writePngs(d, "rgb/2.png", "depth/2.png");
  write(d + "/rgb/2.png", "\x89PNG\r\n\x1a\n garbage");
  const TumSequence s = TumSequence::open(d);
  EXPECT_EQ(errorMessageOf([&] { s.load(1, tumCamera("fr1")); }),
            d + "/rgb/2.png (rgb.txt line 4): cannot decode the image: truncated PNG (no IEND chunk)");
  write(d + "/rgb/2.png", "");
  EXPECT_EQ(errorMessageOf([&] { s.load(1, tumCamera("fr1")); }),
            d + "/rgb/2.png (rgb.txt line 4): cannot decode the image: empty file");
  write(d + "/rgb/2.png", "GIF89a not an image");
  EXPECT_EQ(errorMessageOf([&] { s.load(1, tumCamera("fr1")); }),
            d + "/rgb/2.png (rgb.txt line 4): cannot decode the image: not a PNG or JPEG file");
  // A PNG with one flipped byte inside its image data: the chunk's CRC no longer matches.
  writePngs(d, "rgb/2.png", "depth/2.png");
  {
    std::string png = lightnav::readWholeFile(d + "/rgb/2.png");
    png[png.size() / 2] ^= 0x55;
    write(d + "/rgb/2.png", png);
  }
  EXPECT_EQ(errorMessageOf([&] { s.load(1, tumCamera("fr1")); }),
            d + "/rgb/2.png (rgb.txt line 4): cannot decode the image: damaged PNG (CRC error in chunk IDAT)");
  // An 8-bit "depth" image.
  cv::imwrite(d + "/depth/1.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_EQ(errorMessageOf([&] { s.load(0, tumCamera("fr1")); }),
            d + "/depth/1.png (depth.txt line 2): not a 16-bit depth image (8-bit, 3 channels)");
  // Sizes: depth differs from colour; colour differs from the camera.
  cv::imwrite(d + "/depth/1.png", cv::Mat(240, 320, CV_16UC1, cv::Scalar(1)));
  EXPECT_EQ(errorMessageOf([&] { s.load(0, tumCamera("fr1")); }),
            d + "/depth/1.png (depth.txt line 2): depth image is 320x240 (expected 640x480 as its colour image)");
  writePngs(d, "rgb/1.png", "depth/1.png", 320, 240);
  EXPECT_EQ(errorMessageOf([&] { s.load(0, tumCamera("fr1")); }),
            d + "/rgb/1.png (rgb.txt line 3): image is 320x240 (expected 640x480 for camera 'fr1')");
}

// `lightnav track` decodes every frame into one RgbdInput; reusing its buffers must not let a frame
// keep pixels of the one before, also after a frame that failed to load.
TEST(TumReader, LoadIntoAReusedFrameEqualsAFreshLoad) {
  const std::string d = validFolder("reuse");
  cv::RNG rng(7);
  for (const char* n : {"1", "2", "3"}) {
    cv::Mat rgb(480, 640, CV_8UC3), depth(480, 640, CV_16UC1);
    rng.fill(rgb, cv::RNG::UNIFORM, 0, 256);
    rng.fill(depth, cv::RNG::UNIFORM, 0, 65536);
    cv::imwrite(d + "/rgb/" + n + ".png", rgb);
    cv::imwrite(d + "/depth/" + n + ".png", depth);
  }
  write(d + "/depth.txt", "1.001 depth/1.png\n2.015 depth/2.png\n3.010 depth/3.png\n");  // all three associate
  write(d + "/rgb/2.png", "\x89PNG\r\n\x1a\n garbage");
  const TumSequence s = TumSequence::open(d);
  ASSERT_EQ(s.size(), 3u);
  const RgbdCamera cam = tumCamera("fr1");
  RgbdInput reused;
  for (std::size_t i : {0u, 2u, 1u, 0u, 2u}) {
    if (i == 1) {
      EXPECT_NE(errorMessageOf([&] { s.loadInto(i, cam, reused); }), "");
      continue;
    }
    s.loadInto(i, cam, reused);
    const RgbdInput fresh = s.load(i, cam);
    EXPECT_EQ(reused.timestamp, fresh.timestamp) << "frame " << i;
    EXPECT_EQ(reused.depth_time_offset, fresh.depth_time_offset) << "frame " << i;
    EXPECT_EQ(reused.width, fresh.width);
    EXPECT_EQ(reused.height, fresh.height);
    EXPECT_TRUE(reused.gray == fresh.gray) << "frame " << i;
    EXPECT_TRUE(reused.depth == fresh.depth) << "frame " << i;
  }
}

TEST(TumReader, CameraPresetsAndFiles) {
  const RgbdCamera fr1 = tumCamera("fr1");
  EXPECT_DOUBLE_EQ(fr1.fx, 517.3);
  EXPECT_DOUBLE_EQ(fr1.cy, 255.3);
  EXPECT_DOUBLE_EQ(fr1.depth_factor, 5000);
  EXPECT_TRUE(fr1.hasDistortion());
  EXPECT_FALSE(tumCamera("fr1", false).hasDistortion());
  EXPECT_DOUBLE_EQ(tumCamera("fr2").fx, 520.9);
  EXPECT_DOUBLE_EQ(tumCamera("fr3").fy, 539.2);
  EXPECT_FALSE(tumCamera("fr3").hasDistortion());
  EXPECT_EQ(errorMessageOf([] { cameraFromArgument("fr4"); }), "--camera fr4: unknown camera (expected fr1, fr2, fr3 or FILE.ini)");
  const std::string d = freshDir("camera");
  write(d + "/cam.ini", "[intrinsics]\nfx = 500\nfy = 501\ncx = 320\ncy = 240\ndepth_factor = 1000\n");
  const RgbdCamera c = cameraFromArgument(d + "/cam.ini");
  EXPECT_DOUBLE_EQ(c.fy, 501);
  EXPECT_DOUBLE_EQ(c.depth_factor, 1000);
  EXPECT_EQ(c.width, 640);
  EXPECT_DOUBLE_EQ(c.disparity_sigma, 0);  // the u_R residual unless asked
  write(d + "/stereo.ini", "[intrinsics]\nfx = 500\nfy = 501\ncx = 320\ncy = 240\ndisparity_sigma = 0.08\n");
  EXPECT_DOUBLE_EQ(cameraFromArgument(d + "/stereo.ini").disparity_sigma, 0.08);
  write(d + "/negative.ini", "[intrinsics]\nfx = 500\nfy = 501\ncx = 320\ncy = 240\ndisparity_sigma = -1\n");
  EXPECT_NE(errorMessageOf([&] { cameraFromArgument(d + "/negative.ini"); }).find("disparity_sigma"), std::string::npos);
  write(d + "/bad.ini", "[intrinsics]\nfx = 500\nfy = 501\ncx = 320\n");
  EXPECT_NE(errorMessageOf([&] { cameraFromArgument(d + "/bad.ini"); }).find("[intrinsics] cy"), std::string::npos);
  write(d + "/typo.ini", "[intrinsics]\nfx = 500\nfy = 501\ncx = 320\ncy = 240\nk4 = 1\n");
  EXPECT_NE(errorMessageOf([&] { cameraFromArgument(d + "/typo.ini"); }).find("k4"), std::string::npos);
}
