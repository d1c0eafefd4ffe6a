#pragma once
// The atlas file (internal): DIR/atlas.bin, little-endian,
//   header (24 bytes): magic "LNATLAS\0" (8), format version u32, CRC-32 (zlib) of the payload u32,
//                      payload length u64;
//   payload: the camera, the pyramid, the keyframes, the points (docs/tracker.md lists the fields).
// Reading checks, in this order, and reports the first failure as lightnav::Error "PATH: ...": the
// file opens, holds a header, the magic, the version, the length equals the bytes present, the CRC,
// then every count against the bytes left (no allocation from a damaged count), every id and level
// in range, every number finite, observations and keyframe slots consistent, no trailing bytes.
#include <string>

#include "atlas_data.h"

namespace lightnav::vslam::detail {

std::string encodeAtlas(const AtlasData& data);                             // header + payload
AtlasData decodeAtlas(const std::string& bytes, const std::string& path);   // throws Error "path: ..."

}  // namespace lightnav::vslam::detail
