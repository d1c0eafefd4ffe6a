#pragma once
// Streams the observations of an MRPT rawlog one at a time, without loading the file: both rawlog
// formats (observations-only, and actions + sensory frames, whose observations come out one by one),
// gzip-compressed or plain. Images and range images stored outside the file (MRPT's delayed-load
// convention) are looked up where MRPT's CRawlog::detectImagesDirectory looks: "<dir>/<name>_Images"
// next to it (or "_images", "_IMAGES"), else "<dir>/Images"; their names in the log are relative to
// that folder. Opening a reader sets MRPT's global image path base (CImage::setImagesPathBase) to it,
// as RawLogViewer does. frameFromObservation (mrpt_observation.h) loads them.
//
// A damaged file never surfaces as an MRPT exception dump: a truncated or corrupt file (an object
// cut short, an unknown class, bad gzip data or a gzip stream that ends early) throws lightnav::Error
//   "FILE: corrupt or truncated rawlog at object N (byte B of the uncompressed stream) (expected ...)"
#include <cstddef>
#include <memory>
#include <string>

namespace mrpt::obs {
class CObservation;
class CObservation3DRangeScan;
}  // namespace mrpt::obs

namespace lightnav::render {

class RawlogReader {
 public:
  // Opens `path`. Throws lightnav::Error if it does not exist, is not a regular file, is empty or
  // cannot be read.
  explicit RawlogReader(const std::string& path);
  ~RawlogReader();
  RawlogReader(RawlogReader&&) noexcept;
  RawlogReader& operator=(RawlogReader&&) noexcept;

  // The next observation, or nullptr at the end of the file. Actions (odometry increments of the
  // actions + sensory frames format) and other non-observation objects are skipped and counted.
  std::shared_ptr<mrpt::obs::CObservation> next();
  // The next CObservation3DRangeScan, skipping every other observation; nullptr at the end.
  std::shared_ptr<mrpt::obs::CObservation3DRangeScan> nextRangeScan();

  const std::string& path() const;
  const std::string& externalFilesDirectory() const;  // the folder external file names are relative to
  std::size_t objectsRead() const;     // top-level objects read from the file so far
  std::size_t skippedObjects() const;  // of which actions and other non-observations

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::render
