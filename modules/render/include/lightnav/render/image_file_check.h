#pragma once
// The structural check every image file gets before it is decoded (TUM frames, a rawlog's externally
// stored images): libpng and libjpeg print their complaints about damaged files to stderr (libjpeg may
// even exit()), so damaged files are recognised here first and reported in one line instead.
#include <string>

namespace lightnav::render {

// "" when `bytes` is a complete PNG chunk chain (signature, IHDR first, every CRC right, IEND) or a
// JPEG from its start-of-image to its end-of-image marker (trailing padding allowed); else what is
// wrong, e.g. "damaged PNG (CRC error in chunk IDAT)", "truncated JPEG (no end-of-image marker)",
// "not a PNG or JPEG file", "empty file".
std::string imageFileProblem(const std::string& bytes);

}  // namespace lightnav::render
