#pragma once
// The RGB-D camera of the tracker: pinhole intrinsics, optional radial-tangential lens distortion
// (OpenCV's k1 k2 p1 p2 k3 model, applied to keypoints only, as ORB-SLAM does), the depth image's
// units and the virtual stereo baseline used to turn a depth into a right-image coordinate.
//
// Optical frame: x right, y down, z forward (the TUM and OpenCV convention).
//
// The projection of the paper's eq. 7, pi_d, in the form ORB-SLAM uses for RGB-D cameras: a point
// X_c = (X, Y, Z) in the camera frame maps to
//   u   = fx X / Z + cx
//   v   = fy Y / Z + cy
//   u_R = u - bf / Z          (the "virtual right" coordinate; bf = fx * baseline)
// The paper writes the third component as Z itself; u_R carries the same information (a function of
// Z) in pixel units, so one isotropic pixel covariance per scale level serves all three rows.
// A camera whose depth is far more precise than a keypoint's position (a stereo sensor with subpixel
// disparity) sets disparity_sigma: the residuals then compare the disparity bf / Z on its own, see
// depthResidual.
#include <Eigen/Core>
#include <string>

namespace lightnav::vslam {

struct RgbdCamera {
  std::string name = "custom";
  int width = 640, height = 480;   // (px)
  double fx = 0, fy = 0;           // focal lengths (px)
  double cx = 0, cy = 0;           // principal point (px)
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;  // lens distortion (OpenCV model); all 0 = none
  double depth_factor = 5000;      // depth image value per metre (TUM 5000, lightnav renders 1000)
  double bf = 40.0;                // virtual baseline times fx (px m); ORB-SLAM's TUM value
  // Standard deviation of the virtual disparity bf / Z at the finest ORB level (px; it grows with the
  // level like the keypoint's own). 0: the residual's third row is the virtual right coordinate u_R,
  // with the keypoint's sigma (ORB-SLAM's convention; right for the TUM Kinects, whose depth carries
  // registration and timing errors). > 0: it is the disparity u - u_R, decoupled from the keypoint's
  // position: a keypoint's position error (coarse ORB levels place corners slightly off, which
  // u_R inherits) then no longer moves the depth, and the depth pins the scale of the motion.
  double disparity_sigma = 0;
  // Rolling shutter: the rows are exposed one after the other over `readout` seconds, top row first,
  // the frame's timestamp being the middle row's time. 0: a global shutter.
  double readout = 0;

  bool hasDistortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }
  // Undistorted -> distorted pixel coordinates (the forward lens model).
  Eigen::Vector2d distort(const Eigen::Vector2d& undistortedPx) const;
  // Distorted -> undistorted pixel coordinates (iterative inverse of distort()).
  Eigen::Vector2d undistort(const Eigen::Vector2d& distortedPx) const;
  // Where an undistorted position seen at image row `row` would appear at the middle row's time, for
  // a camera turning at `omega` (rad/s, camera frame): the bearing rotated by exp(omega tau), tau the
  // row's time offset. Identity without a rolling shutter.
  Eigen::Vector2d rollingShutterCorrect(const Eigen::Vector2d& undistortedPx, double row, const Eigen::Vector3d& omega) const;
};

// The TUM RGB-D cameras: "fr1" (fx 517.3 fy 516.5 cx 318.6 cy 255.3, with the published Freiburg 1
// distortion k1 0.2624 k2 -0.9531 p1 -0.0054 p2 0.0026 k3 1.1633), "fr2" (520.9 521.0 325.1 249.7,
// distortion 0.2312 -0.7849 -0.0033 -0.0001 0.9172), "fr3" (535.4 539.2 320.1 247.6, no distortion);
// depth factor 5000, 640x480. `undistort = false` gives the same intrinsics without distortion.
// fr1 and fr2 are Kinect v1 colour cameras, which have a rolling shutter: readout = `kinectReadout`
// (docs/tracker.md: our estimate, no datasheet figure is published). fr3 (a Kinect too) likewise.
// Throws lightnav::Error for any other name.
inline constexpr double kKinectReadout = 0.02;  // (s)
RgbdCamera tumCamera(const std::string& name, bool undistort = true);

// A camera INI file, section [intrinsics]: fx fy cx cy (required), width height (default 640 480),
// k1 k2 p1 p2 k3 (default 0), depth_factor (default 5000), bf (default 40), readout (s, default 0),
// disparity_sigma (px, default 0).
// Unknown keys or sections are errors ("FILE: [intrinsics] key: ...").
RgbdCamera loadCameraFile(const std::string& path);

// "fr1" | "fr2" | "fr3" (tumCamera) or the path of a camera INI file (loadCameraFile).
RgbdCamera cameraFromArgument(const std::string& nameOrPath);

// pi_d: (u, v, u_R) of a camera-frame point. Z must be > 0 (callers check).
Eigen::Vector3d projectRgbd(const RgbdCamera& cam, const Eigen::Vector3d& Xc);
// d pi_d / d X_c (3x3).
Eigen::Matrix3d projectRgbdJacobian(const RgbdCamera& cam, const Eigen::Vector3d& Xc);
// The third residual of an RGB-D observation with keypoint column u and virtual right coordinate
// uRight, against p = projectRgbd(X_c), in units where the keypoint level's sigma applies:
// uRight - p_R (disparity_sigma = 0), else ((u - uRight) - (p_u - p_R)) / disparity_sigma.
// (Inline: it runs for every observation of every BA step.)
inline double depthResidual(const RgbdCamera& cam, double u, double uRight, const Eigen::Vector3d& p) {
  return cam.disparity_sigma <= 0 ? uRight - p.z() : ((u - uRight) - (p.x() - p.z())) / cam.disparity_sigma;
}
// projectRgbdJacobian with its third row for depthResidual's predicted part: residual (u, v,
// depthResidual) = observed - predicted has the Jacobian -depthResidualJacobian wrt X_c.
Eigen::Matrix3d depthResidualJacobian(const RgbdCamera& cam, const Eigen::Vector3d& Xc);
// The monocular part (u, v).
Eigen::Vector2d projectPinhole(const RgbdCamera& cam, const Eigen::Vector3d& Xc);

// Back-projection of an (undistorted) pixel with z-depth z (m) to the camera frame.
Eigen::Vector3d backProject(const RgbdCamera& cam, double u, double v, double z);

}  // namespace lightnav::vslam
