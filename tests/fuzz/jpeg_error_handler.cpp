// Linked into fuzz_rawlog: libjpeg's error handler throws instead of calling exit().
//
// MRPT 2.5 decodes JPEG data inside serialised images (mrpt::img::CImage::loadFromStreamAsJPEG) with
// libjpeg's default error manager, whose error_exit prints the message and calls exit(): a damaged
// image ends the whole program (lightnav track exits 1 without its error line; "Bugs found" in
// docs/RELIABILITY.md). This replacement of jpeg_std_error (found before libjpeg's by the dynamic
// linker) sets up the default manager and then an error_exit that throws std::runtime_error, which
// MRPT lets through and RawlogReader reports as lightnav::Error: what MRPT should do (its own
// setjmp/longjmp handler, as OpenCV has). libjpeg's memory for the abandoned decompressor is then
// never freed, so LeakSanitizer ignores allocations made inside libjpeg (allocation_cap.cpp).
#include <dlfcn.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include <jpeglib.h>

namespace {

[[noreturn]] void throwingErrorExit(j_common_ptr cinfo) {
  char message[JMSG_LENGTH_MAX];
  (*cinfo->err->format_message)(cinfo, message);
  throw std::runtime_error(std::string("libjpeg: ") + message);
}

}  // namespace

extern "C" struct jpeg_error_mgr* jpeg_std_error(struct jpeg_error_mgr* err) {
  using Fn = struct jpeg_error_mgr* (*)(struct jpeg_error_mgr*);
  static const Fn real = reinterpret_cast<Fn>(::dlsym(RTLD_NEXT, "jpeg_std_error"));
  struct jpeg_error_mgr* mgr = real(err);
  mgr->error_exit = throwingErrorExit;
  return mgr;
}
