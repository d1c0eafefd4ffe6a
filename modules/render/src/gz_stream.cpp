#include "gz_stream.h"

#include <sys/stat.h>

#include <climits>
#include <stdexcept>

namespace lightnav::render::detail {

bool GzFileStream::open(const std::string& path, Mode mode, int compressionLevel) {
  close();
  path_ = path;
  const std::string flags = mode == Mode::Read ? "rb" : "wb" + std::to_string(compressionLevel);
  file_ = gzopen(path.c_str(), flags.c_str());
  struct stat st {};
  fileSize_ = ::stat(path.c_str(), &st) == 0 ? std::uint64_t(st.st_size) : 0;
  ranShort_ = false;
  return file_ != nullptr;
}

bool GzFileStream::close() {
  if (!file_) return true;
  const int rc = gzclose(file_);
  file_ = nullptr;
  return rc == Z_OK;
}

GzFileStream::~GzFileStream() { close(); }

size_t GzFileStream::Read(void* buffer, size_t count) {
  if (!file_) return 0;
  size_t total = 0;
  auto* out = static_cast<char*>(buffer);
  while (total < count) {  // gzread takes an unsigned int count
    const unsigned chunk = unsigned(std::min<size_t>(count - total, INT_MAX));
    const int n = gzread(file_, out + total, chunk);
    if (n <= 0) break;
    total += size_t(n);
  }
  if (total < count) ranShort_ = true;
  return total;
}

size_t GzFileStream::Write(const void* buffer, size_t count) {
  if (!file_) return 0;
  size_t total = 0;
  const auto* in = static_cast<const char*>(buffer);
  while (total < count) {
    const unsigned chunk = unsigned(std::min<size_t>(count - total, INT_MAX));
    const int n = gzwrite(file_, in + total, chunk);
    if (n <= 0) break;
    total += size_t(n);
  }
  return total;
}

uint64_t GzFileStream::Seek(int64_t, TSeekOrigin) { throw std::logic_error("GzFileStream: seeking is not supported"); }

uint64_t GzFileStream::getTotalBytesCount() const { return fileSize_; }

uint64_t GzFileStream::getPosition() const { return file_ ? uint64_t(gztell(file_)) : 0; }

int GzFileStream::zlibError() const {
  if (!file_) return Z_OK;
  int code = Z_OK;
  gzerror(file_, &code);
  return code;
}

}  // namespace lightnav::render::detail
