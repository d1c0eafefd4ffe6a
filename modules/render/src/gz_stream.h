#pragma once
// An mrpt::io::CStream over a zlib gzFile that, unlike MRPT's CFileGZ*Stream, reports what went
// wrong: whether a read ran out of data, and zlib's error state (a gzip stream that ends early, bad
// gzip data, a failed write or close). Plain (uncompressed) files are read transparently, as MRPT
// does. Used by the rawlog reader and writer to turn damaged files into one clear error.
#include <zlib.h>

#include <mrpt/io/CStream.h>

#include <string>

namespace lightnav::render::detail {

class GzFileStream : public mrpt::io::CStream {
 public:
  enum class Mode { Read, Write };
  // Opens `path`; false (and errnoText() set) if it cannot be opened. Level: gzip 0..9 for writing.
  bool open(const std::string& path, Mode mode, int compressionLevel = 1);
  // Closes the file; false if zlib reports an error (for writing: the data may not be on disk).
  bool close();
  ~GzFileStream() override;

  size_t Read(void* buffer, size_t count) override;
  size_t Write(const void* buffer, size_t count) override;
  uint64_t Seek(int64_t offset, TSeekOrigin origin) override;
  uint64_t getTotalBytesCount() const override;  // size of the file on disk
  uint64_t getPosition() const override;         // offset in the uncompressed data
  std::string getStreamDescription() const override { return "gzip file '" + path_ + "'"; }

  // True once a read returned fewer bytes than asked for (end of data, or an error).
  bool ranShort() const { return ranShort_; }
  void clearRanShort() { ranShort_ = false; }
  // zlib's error code (Z_OK, Z_BUF_ERROR: the gzip data ends early, Z_DATA_ERROR: damaged data, ...).
  int zlibError() const;

 private:
  gzFile file_ = nullptr;
  std::string path_;
  std::uint64_t fileSize_ = 0;
  bool ranShort_ = false;
};

}  // namespace lightnav::render::detail
