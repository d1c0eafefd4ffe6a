#pragma once
// Image files read as the TUM reader reads them (tum_reader.cpp): the structural check (no damaged
// file reaches libpng's or libjpeg's stderr), then lightnav's PNG decoder or OpenCV. Also what
// RawlogFrames reads a rawlog's externally stored intensity images with, so that a TUM sequence
// and the same sequence imported as a rawlog (lightnav import-tum) give the tracker the same pixels.
#include <cstdint>
#include <string>
#include <vector>

namespace lightnav::vslam {

// Decodes the colour or grey image file `path` to 8-bit grey (libpng's RGB-to-grey weights, as
// OpenCV's IMREAD_GRAYSCALE) into `grey`, row-major. Throws lightnav::Error
// "PATH (ORIGIN): cannot decode the image: ..." for a damaged, truncated or unreadable file.
void loadGreyImageFile(const std::string& path, const std::string& origin, int& width, int& height,
                       std::vector<std::uint8_t>& grey);

}  // namespace lightnav::vslam
