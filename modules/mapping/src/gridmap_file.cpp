// MRPT's .gridmap: the COccupancyGridMap2D serialization in a gzip stream, as MRPT's
// CFileGZOutputStream writes it. Compression and decompression are done here in memory with zlib, so
// a damaged file is recognised by gzip's CRC-32 and length before MRPT deserialises a single byte.
#include <zlib.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <stdexcept>
#include <string>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/mapping/grid_files.h"
#include "mrpt_grid.h"

namespace lightnav::mapping {

namespace {

constexpr int kGzipWindowBits = 15 + 16;            // zlib: gzip header and trailer
constexpr std::size_t kMaxUncompressed = 1u << 30;  // 1 GiB: no real grid is near it

std::string gzipCompress(const void* data, std::size_t size) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, kGzipWindowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib deflateInit2 failed");
  std::string out(deflateBound(&z, uLong(size)), '\0');
  z.next_in = static_cast<Bytef*>(const_cast<void*>(data));
  z.avail_in = uInt(size);
  z.next_out = reinterpret_cast<Bytef*>(&out[0]);
  z.avail_out = uInt(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("zlib deflate failed");
  return out;
}

std::string gzipDecompress(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 18 || (unsigned char)bytes[0] != 0x1f || (unsigned char)bytes[1] != 0x8b)
    throw Error(path + ": not an MRPT gridmap (expected a gzip stream)");
  z_stream z{};
  if (inflateInit2(&z, kGzipWindowBits) != Z_OK) throw std::runtime_error("zlib inflateInit2 failed");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = uInt(bytes.size());
  std::string out;
  int rc = Z_OK;
  char chunk[1 << 16];
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
    if (out.size() > kMaxUncompressed) rc = Z_MEM_ERROR;
  }
  const std::string msg = z.msg ? z.msg : "";
  const uInt left = z.avail_in;
  inflateEnd(&z);
  if (rc == Z_BUF_ERROR) throw Error(path + ": truncated gridmap (the gzip stream ends early)");
  if (rc == Z_MEM_ERROR) throw Error(path + ": corrupt gridmap (more than 1 GiB uncompressed)");
  if (rc != Z_STREAM_END) throw Error(path + ": corrupt gridmap (gzip: " + (msg.empty() ? "bad data" : msg) + ")");
  if (left != 0) throw Error(path + ": corrupt gridmap (" + std::to_string(left) + " bytes after the gzip stream)");
  return out;
}

}  // namespace

void saveGridMap(const std::string& path, const OccupancyGrid& grid) {
  mrpt::maps::COccupancyGridMap2D map;
  try {
    copyToMrpt(grid, map);
  } catch (const std::logic_error&) {
    // MRPT keeps a grid's bounds at multiples of its resolution; a grid loaded from elsewhere (a
    // map_server map's origin can be anything) would move by a part of a cell. Found by fuzz_grid.
    throw Error(path + ": cannot save as an MRPT gridmap: origin (" + std::to_string(grid.origin_x) + ", " +
                std::to_string(grid.origin_y) + ") is not a multiple of the resolution " + std::to_string(grid.resolution));
  }
  mrpt::io::CMemoryStream mem;
  mrpt::serialization::archiveFrom(mem) << map;
  writeFileAtomically(path, gzipCompress(mem.getRawBufferData(), std::size_t(mem.getTotalBytesCount())));
}

OccupancyGrid loadGridMap(const std::string& path) {
  const std::string raw = gzipDecompress(path, readWholeFile(path));
  mrpt::io::CMemoryStream mem;
  mem.assignMemoryNotOwn(raw.data(), raw.size());
  mrpt::maps::COccupancyGridMap2D::Ptr map;
  try {
    map = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(mrpt::serialization::archiveFrom(mem).ReadObject());
  } catch (const std::exception&) {
    // MRPT's message is a multi-line backtrace: not for users.
    throw Error(path + ": corrupt gridmap (not a readable MRPT serialization)");
  }
  if (!map) throw Error(path + ": not an MRPT gridmap (the object is not a COccupancyGridMap2D)");
  if (mem.getPosition() != mem.getTotalBytesCount())
    throw Error(path + ": corrupt gridmap (" + std::to_string(mem.getTotalBytesCount() - mem.getPosition()) +
                " bytes after the grid)");
  if (map->getSizeX() == 0 || map->getSizeY() == 0 || !(map->getResolution() > 0))
    throw Error(path + ": corrupt gridmap (empty grid)");
  return copyFromMrpt(*map);
}

}  // namespace lightnav::mapping
