#include "lightnav/render/rawlog_reader.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <deque>

#include "gz_stream.h"
#include "lightnav/common/error.h"

namespace lightnav::render {
namespace {

bool isDirectory(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Where MRPT looks for a rawlog's externally stored files (CRawlog::detectImagesDirectory, what
// RawLogViewer and rawlog-edit use): "<dir>/<name without extension>_Images" (or "_images",
// "_IMAGES"), else "<dir>/Images". The files' names in the log are relative to that folder.
std::string externalImagesDirectory(const std::string& path) {
  const auto slash = path.rfind('/');
  const auto dot = path.rfind('.');
  const std::string stem = (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ? path.substr(0, dot) : path;
  for (const char* suffix : {"_Images", "_images", "_IMAGES"})
    if (isDirectory(stem + suffix)) return stem + suffix;
  return slash == std::string::npos ? std::string("Images") : path.substr(0, slash + 1) + "Images";
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

struct RawlogReader::Impl {
  std::string path, imagesDirectory;
  detail::GzFileStream file;
  std::deque<std::shared_ptr<mrpt::obs::CObservation>> pending;  // the rest of a sensory frame
  std::size_t objects = 0, skipped = 0;
  bool atEnd = false;

  [[noreturn]] void corrupt(std::uint64_t offset, const std::string& why) const {
    throw Error(path + ": corrupt or truncated rawlog at object " + std::to_string(objects + 1) + " (byte " +
                std::to_string(offset) + " of the uncompressed stream): " + why +
                " (expected a complete MRPT-serialized object)");
  }

  // The next top-level object, or nullptr at a clean end of the file (between two objects).
  mrpt::serialization::CSerializable::Ptr readObject() {
    const std::uint64_t before = file.getPosition();
    file.clearRanShort();
    std::string mrptMessage;
    try {
      auto archive = mrpt::serialization::archiveFrom(file);
      mrpt::serialization::CSerializable::Ptr obj = archive.ReadObject();
      if (!obj) corrupt(before, "a null object");
      return obj;
    } catch (const Error&) {
      throw;
    } catch (const std::bad_alloc&) {
      mrptMessage = "bad_alloc";
    } catch (const std::exception& e) {
      mrptMessage = e.what();  // multi-line, with a backtrace: only used to pick the reason below
    }
    const int zerr = file.zlibError();
    const bool nothingRead = file.getPosition() == before;
    if (nothingRead && file.ranShort() && zerr == Z_OK) return nullptr;  // the end, between objects
    if (zerr == Z_BUF_ERROR) corrupt(before, "the gzip data ends early");
    if (zerr == Z_DATA_ERROR) corrupt(before, "the gzip data is damaged");
    if (zerr != Z_OK) corrupt(before, "the gzip stream cannot be read");
    if (file.ranShort()) corrupt(before, "the file ends inside the object");
    if (contains(mrptMessage, "not registered")) corrupt(before, "an object of a class unknown to MRPT");
    if (mrptMessage == "bad_alloc") corrupt(before, "the object declares an impossible size");
    corrupt(before, "the bytes do not decode as an MRPT object");
  }
};

RawlogReader::RawlogReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(path + ": cannot open rawlog: no such file");
  if (!S_ISREG(st.st_mode)) throw Error(path + ": cannot open rawlog: not a regular file");
  if (st.st_size == 0) throw Error(path + ": empty file (expected an MRPT rawlog)");
  if (!impl_->file.open(path, detail::GzFileStream::Mode::Read))
    throw Error(path + ": cannot open rawlog: " + std::strerror(errno));
  // Always set: a log whose images are missing must not find others relative to the working directory.
  impl_->imagesDirectory = externalImagesDirectory(path);
  mrpt::img::CImage::setImagesPathBase(impl_->imagesDirectory);
}

RawlogReader::~RawlogReader() = default;
RawlogReader::RawlogReader(RawlogReader&&) noexcept = default;
RawlogReader& RawlogReader::operator=(RawlogReader&&) noexcept = default;

std::shared_ptr<mrpt::obs::CObservation> RawlogReader::next() {
  Impl& im = *impl_;
  while (im.pending.empty()) {
    if (im.atEnd) return nullptr;
    auto obj = im.readObject();
    if (!obj) {
      im.atEnd = true;
      return nullptr;
    }
    ++im.objects;
    if (auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj)) return obs;
    if (auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj)) {
      for (const auto& o : *frame)
        if (o) im.pending.push_back(o);
      continue;
    }
    ++im.skipped;  // an action collection (odometry increments) or another kind of object
  }
  auto obs = im.pending.front();
  im.pending.pop_front();
  return obs;
}

std::shared_ptr<mrpt::obs::CObservation3DRangeScan> RawlogReader::nextRangeScan() {
  while (auto obs = next())
    if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs)) return scan;
  return nullptr;
}

const std::string& RawlogReader::path() const { return impl_->path; }
const std::string& RawlogReader::externalFilesDirectory() const { return impl_->imagesDirectory; }
std::size_t RawlogReader::objectsRead() const { return impl_->objects; }
std::size_t RawlogReader::skippedObjects() const { return impl_->skipped; }

}  // namespace lightnav::render
