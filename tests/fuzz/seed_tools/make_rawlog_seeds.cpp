// Seeds for fuzz_rawlog derived from lightnav's tiny recording (tests/fuzz/corpus/README.md): the
// rawlog shapes lightnav must read besides its own recordings. Writes, in the current folder,
//   head3.rawlog      the recording's first three objects, uncompressed
//   sf_format.rawlog  the actions + sensory frames format (odometry action, scan + pose per frame)
//   sf_only.rawlog    sensory frames without actions (fuzz_rawlog skips inputs naming
//                     CActionRobotMovement2D, a known MRPT crash)
//   variants.rawlog   a range (not depth) image with grey intensity, a scan without intensity, and
//                     one whose intrinsics differ from the first
//   make_rawlog_seeds RECORDING.rawlog[.gz]
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>
#include <iostream>
#include <vector>
using namespace mrpt;
int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_rawlog_seeds RECORDING.rawlog\n";
    return 2;
  }
  io::CFileGZInputStream in(argv[1]);
  auto ar = serialization::archiveFrom(in);
  std::vector<serialization::CSerializable::Ptr> objs;
  try { while (true) objs.push_back(ar.ReadObject()); } catch (...) {}
  std::cerr << objs.size() << " objects\n";
  std::vector<obs::CObservation3DRangeScan::Ptr> scans;
  std::vector<obs::CObservation::Ptr> poses;
  for (auto& o : objs) {
    if (auto s = std::dynamic_pointer_cast<obs::CObservation3DRangeScan>(o)) scans.push_back(s);
    if (auto p = std::dynamic_pointer_cast<obs::CObservationRobotPose>(o)) poses.push_back(p);
  }
  {  // the first three objects, plain
    io::CFileOutputStream f("head3.rawlog");
    auto a = serialization::archiveFrom(f);
    for (int i = 0; i < 3; ++i) a << *objs[i];
  }
  {  // actions + sensory frames format
    io::CFileOutputStream f("sf_format.rawlog");
    auto a = serialization::archiveFrom(f);
    for (int i = 0; i < 2; ++i) {
      obs::CActionCollection acts;
      obs::CActionRobotMovement2D mov;
      mov.computeFromOdometry(poses::CPose2D(0.05, 0, 0.01), obs::CActionRobotMovement2D::TMotionModelOptions());
      acts.insert(mov);
      a << acts;
      obs::CSensoryFrame sf;
      sf.insert(scans[i]);
      sf.insert(poses[i]);
      a << sf;
    }
  }
  {  // sensory frames only
    io::CFileOutputStream f("sf_only.rawlog");
    auto a = serialization::archiveFrom(f);
    for (int i = 0; i < 2; ++i) {
      obs::CSensoryFrame sf;
      sf.insert(scans[i]);
      sf.insert(poses[i]);
      a << sf;
    }
  }
  {  // a range (not depth) image, grey intensity, no intensity on the second
    io::CFileOutputStream f("variants.rawlog");
    auto a = serialization::archiveFrom(f);
    auto s = std::make_shared<obs::CObservation3DRangeScan>(*scans[0]);
    s->range_is_depth = false;
    s->intensityImage = s->intensityImage.grayscale();
    a << *s;
    auto s2 = std::make_shared<obs::CObservation3DRangeScan>(*scans[1]);
    s2->hasIntensityImage = false;
    s2->intensityImage = img::CImage();
    a << *s2;
    auto s3 = std::make_shared<obs::CObservation3DRangeScan>(*scans[2]);
    s3->cameraParams.fx(s3->cameraParams.fx() * 2);
    a << *s3;
  }
  return 0;
}
