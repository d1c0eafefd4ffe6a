#pragma once
// A test read of a whole rawlog in a child process, before the real one.
//
// Why: MRPT 2.5's deserialiser crashes the process on some damaged rawlogs (a null pointer read,
// an impossible allocation written through, libjpeg's exit(); docs/RELIABILITY.md "Bugs found" 2),
// before lightnav sees anything it could reject. Reading the file once in a child process turns
// such a crash into a lightnav::Error for the caller:
//   "FILE: damaged rawlog: MRPT's reader crashed on it (Segmentation fault) in a test read"
// A file the reader rejects cleanly gives the reader's own message; a good file returns, and the
// caller then reads it in its own process. The child's output (MRPT's and libjpeg's messages, a
// sanitizer's report) goes to /dev/null: the user sees one line.
//
// The child's address space is capped at its size at the fork + 1 GiB (not under AddressSanitizer),
// so that a size the file declares fails at once instead of costing gigabytes for seconds.
//
// The child is a fork(): call this before the process starts threads. If the child is stopped by
// an interrupt (Ctrl-C reaches the whole process group), Interrupted is thrown.
#include <string>

namespace lightnav::render {

// Reads every object of the rawlog at `path` (and the images of every RGB-D observation, as
// frameFromObservation does) in a child process. Throws lightnav::Error when the file is damaged.
void probeRawlog(const std::string& path);

}  // namespace lightnav::render
