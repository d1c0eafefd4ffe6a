// RgbdFrame <-> mrpt::obs::CObservation3DRangeScan: values, intrinsics, poses, and MRPT's own
// unprojection of the range image landing on the true geometry (the axis conventions agree).
#include <gtest/gtest.h>

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <cstring>

#include "lightnav/common/error.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"
#include "render_test_support.h"

namespace lightnav::render {
namespace {

RgbdFrame paperRoomFrame(const RenderOptions& options = RenderOptions{}) {
  const world::Scenario s = world::loadScenario(test::paperRoomPath());
  Renderer renderer(s, options);
  return renderer.render({-4.2, -2.0, deg2rad(30)}, 12.5, 375);
}

TEST(MrptObservation, CarriesDepthColourIntrinsicsPoseAndTime) {
  const RgbdFrame f = paperRoomFrame();
  mrpt::obs::CObservation3DRangeScan obs;
  toObservation(f, obs, "CAMERA", 10.0);
  EXPECT_EQ(obs.sensorLabel, "CAMERA");
  EXPECT_NEAR(mrpt::Clock::toDouble(obs.timestamp), kSimulationEpoch + 12.5, 1e-6);  // t = 0 stays valid in MRPT
  ASSERT_TRUE(obs.hasRangeImage);
  EXPECT_TRUE(obs.range_is_depth);
  EXPECT_FLOAT_EQ(obs.rangeUnits, 0.001f);
  ASSERT_EQ(obs.rangeImage.rows(), 480);
  ASSERT_EQ(obs.rangeImage.cols(), 640);
  for (int r = 0; r < 480; r += 7)
    for (int c = 0; c < 640; c += 5) ASSERT_EQ(obs.rangeImage(r, c), f.depthAt(c, r));
  ASSERT_TRUE(obs.hasIntensityImage);
  ASSERT_TRUE(obs.intensityImage.isColor());
  EXPECT_EQ(obs.intensityImage.getWidth(), 640u);
  EXPECT_EQ(obs.intensityImage.getHeight(), 480u);
  // MRPT images are BGR: channel 2 is red.
  for (int r = 0; r < 480; r += 31)
    for (int c = 0; c < 640; c += 17) {
      EXPECT_EQ(*obs.intensityImage(c, r, 2), f.rgbAt(c, r)[0]);
      EXPECT_EQ(*obs.intensityImage(c, r, 1), f.rgbAt(c, r)[1]);
      EXPECT_EQ(*obs.intensityImage(c, r, 0), f.rgbAt(c, r)[2]);
    }
  for (const auto* cam : {&obs.cameraParams, &obs.cameraParamsIntensity}) {
    EXPECT_EQ(cam->ncols, 640u);
    EXPECT_EQ(cam->nrows, 480u);
    EXPECT_DOUBLE_EQ(cam->fx(), f.intrinsics.fx);
    EXPECT_DOUBLE_EQ(cam->fy(), f.intrinsics.fy);
    EXPECT_DOUBLE_EQ(cam->cx(), f.intrinsics.cx);
    EXPECT_DOUBLE_EQ(cam->cy(), f.intrinsics.cy);
  }
  EXPECT_TRUE(obs.doDepthAndIntensityCamerasCoincide());
  EXPECT_NEAR(obs.sensorPose.x(), 0.12, 1e-12);
  EXPECT_NEAR(obs.sensorPose.z(), 0.25, 1e-12);
  EXPECT_NEAR(obs.sensorPose.pitch(), 0, 1e-12);
  EXPECT_FLOAT_EQ(obs.maxRange, 10.f);
}

TEST(MrptObservation, RoundTripsThroughFrameFromObservation) {
  const RgbdFrame f = paperRoomFrame();
  const auto obs = makeObservation(f);
  const RgbdFrame back = frameFromObservation(*obs, "observation", kSimulationEpoch);
  EXPECT_EQ(back.rgb, f.rgb);
  EXPECT_EQ(back.depth_mm, f.depth_mm);
  EXPECT_EQ(back.width(), 640);
  EXPECT_EQ(back.height(), 480);
  EXPECT_DOUBLE_EQ(back.intrinsics.fx, f.intrinsics.fx);
  EXPECT_DOUBLE_EQ(back.intrinsics.cy, f.intrinsics.cy);
  EXPECT_NEAR(back.timestamp, f.timestamp, 1e-6);
  EXPECT_NEAR(back.sensor_on_car.x, f.sensor_on_car.x, 1e-12);
  EXPECT_NEAR(back.sensor_on_car.z, f.sensor_on_car.z, 1e-12);
  EXPECT_NEAR(back.sensor_on_car.pitch, f.sensor_on_car.pitch, 1e-12);
}

// MRPT's own unprojection (sensor pose on the car, car pose in the world) puts every depth pixel on
// the true scene geometry: both sides agree on intrinsics, axes and poses.
TEST(MrptObservation, MrptUnprojectionLandsOnTheTrueGeometry) {
  Config cfg = Config::fromFile(test::paperRoomPath());
  cfg.set("camera", "mount", "0.12 0.03 0.3 12");  // pitched down 12 deg, off-centre
  const world::Scenario tilted = world::scenarioFromConfig(cfg);
  Renderer renderer(tilted, RenderOptions::exact());
  const Pose2 car{-4.2, -2.0, deg2rad(30)};
  const RgbdFrame f = renderer.render(car, 0, 0);
  mrpt::obs::CObservation3DRangeScan obs;
  toObservation(f, obs);
  mrpt::obs::T3DPointsProjectionParams params;
  params.takeIntoAccountSensorPoseOnRobot = true;
  params.robotPoseInTheWorld = mrpt::poses::CPose3D(car.x, car.y, 0, car.theta, 0, 0);
  obs.unprojectInto(obs, params);
  ASSERT_GT(obs.points3D_x.size(), 250000u);
  double worst = 0;
  for (std::size_t i = 0; i < obs.points3D_x.size(); ++i) {
    const test::Point p = {obs.points3D_x[i], obs.points3D_y[i], obs.points3D_z[i]};
    worst = std::max(worst, test::nearestSurface(tilted, p).distance);
  }
  EXPECT_LT(worst, 0.001);
}

TEST(MrptObservation, ConvertsRangesAndGreyImagesOfOtherCameras) {
  mrpt::obs::CObservation3DRangeScan obs;
  obs.hasRangeImage = true;
  obs.range_is_depth = false;  // ranges along each pixel's ray
  obs.rangeUnits = 0.002f;
  obs.rangeImage_setSize(2, 3);
  obs.cameraParams.ncols = 3, obs.cameraParams.nrows = 2;
  obs.cameraParams.setIntrinsicParamsFromValues(2.0, 2.0, 1.0, 0.5);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) obs.rangeImage(r, c) = 1000;  // 2 m along the ray
  obs.hasIntensityImage = true;
  obs.intensityImage = mrpt::img::CImage(3, 2, mrpt::img::CH_GRAY);
  *obs.intensityImage(2, 1) = 77;
  const RgbdFrame f = frameFromObservation(obs);
  // Pixel (0, 0): ray (x, y) = (-0.5, -0.25): depth = 2 / sqrt(1 + 0.25 + 0.0625) = 1.7457 m.
  EXPECT_EQ(f.depthAt(0, 0), 1746);
  EXPECT_EQ(f.depthAt(1, 0), std::uint16_t(std::lround(2000 / std::sqrt(1 + 0.0625))));
  EXPECT_EQ(f.rgbAt(2, 1)[0], 77);
  EXPECT_EQ(f.rgbAt(2, 1)[2], 77);

  obs.intensityImage = mrpt::img::CImage(4, 2, mrpt::img::CH_RGB);
  try {
    frameFromObservation(obs, "x.rawlog: observation 3");
    FAIL() << "a colour image of another size must be rejected";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.rawlog: observation 3: colour image is 4x2 but the range image is 3x2"),
              std::string::npos)
        << e.what();
  }
  obs.hasRangeImage = false;
  EXPECT_THROW(frameFromObservation(obs), Error);
}

// Found by fuzzing: MRPT reads a rawlog's bools as raw bytes, so a damaged file leaves values other
// than 0 and 1 in them; reading those was undefined behaviour (UBSan: "load of value 17, which is not
// a valid value for type 'bool'"). Any non-zero byte is true, as MRPT takes it.
TEST(MrptObservation, FlagsWithDamagedBytesCountAsSet) {
  mrpt::obs::CObservation3DRangeScan obs;
  obs.rangeImage_setSize(2, 3);
  obs.cameraParams.setIntrinsicParamsFromValues(2.0, 2.0, 1.0, 0.5);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) obs.rangeImage(r, c) = 1000;
  obs.intensityImage = mrpt::img::CImage(3, 2, mrpt::img::CH_GRAY);
  const unsigned char damaged = 17;
  std::memcpy(&obs.hasRangeImage, &damaged, 1);
  std::memcpy(&obs.range_is_depth, &damaged, 1);
  std::memcpy(&obs.hasIntensityImage, &damaged, 1);
  const RgbdFrame f = frameFromObservation(obs);
  EXPECT_EQ(f.depthAt(0, 0), 1000);  // range_is_depth: taken as depth
  EXPECT_EQ(f.rgb.size(), 3u * 2u * 3u);
}

// The "externally stored" flags and names are protected; a derived type names them to damage them.
struct DamageableScan : mrpt::obs::CObservation3DRangeScan {
  static bool& externalFlag(mrpt::obs::CObservation3DRangeScan& o) {
    return o.*(&DamageableScan::m_rangeImage_external_stored);
  }
  static std::string& externalName(mrpt::obs::CObservation3DRangeScan& o) {
    return o.*(&DamageableScan::m_rangeImage_external_file);
  }
};
struct DamageableImage : mrpt::img::CImage {
  static bool& externalFlag(mrpt::img::CImage& img) { return img.*(&DamageableImage::m_imgIsExternalStorage); }
  static std::string& externalName(mrpt::img::CImage& img) { return img.*(&DamageableImage::m_externalFile); }
};

mrpt::obs::CObservation3DRangeScan smallScan() {
  mrpt::obs::CObservation3DRangeScan obs;
  obs.rangeImage_setSize(2, 3);
  obs.hasRangeImage = true;
  obs.cameraParams.setIntrinsicParamsFromValues(2.0, 2.0, 1.0, 0.5);
  obs.intensityImage = mrpt::img::CImage(3, 2, mrpt::img::CH_GRAY);
  obs.hasIntensityImage = true;
  return obs;
}

std::string conversionError(const mrpt::obs::CObservation3DRangeScan& obs) {
  try {
    frameFromObservation(obs, "frame 4");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// A fuzzed rawlog left 7 in the range image's flag; MRPT then reads an external name, possibly empty.
TEST(MrptObservation, DamagedExternalStorageFlagsCountAsSetAndEachProblemIsOneLine) {
  const unsigned char damaged = 7;
  mrpt::obs::CObservation3DRangeScan range = smallScan();
  std::memcpy(&DamageableScan::externalFlag(range), &damaged, 1);
  EXPECT_EQ(conversionError(range),
            "frame 4: range image is marked as stored in an external file but names '' (expected a file name)");
  DamageableScan::externalName(range) = "/nonexistent/r.bin";
  EXPECT_EQ(conversionError(range), "/nonexistent/r.bin: missing external range image of frame 4");

  mrpt::obs::CObservation3DRangeScan colour = smallScan();
  std::memcpy(&DamageableImage::externalFlag(colour.intensityImage), &damaged, 1);
  EXPECT_EQ(conversionError(colour),
            "frame 4: colour image is marked as stored in an external file but names '' (expected a file name)");
  DamageableImage::externalName(colour.intensityImage) = "/nonexistent/c.png";
  EXPECT_EQ(conversionError(colour), "/nonexistent/c.png: missing external intensity image of frame 4");
}

}  // namespace
}  // namespace lightnav::render
