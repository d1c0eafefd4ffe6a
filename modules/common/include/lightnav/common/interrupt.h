#pragma once
// Ctrl-C (SIGINT) and SIGTERM as a request to stop. The handlers only set a flag; long loops (a
// drive's control cycles, a tracked sequence's frames, a bench's runs) poll it and throw Interrupted,
// so the stack unwinds: files being written under a temporary name are removed by their writers'
// destructors, files already renamed (complete) stay. A second signal while the first is being
// honoured ends the process at once (exit 130).
#include <stdexcept>

namespace lightnav {

// Not a lightnav::Error (that means bad input): the CLI reports it and exits 130 (128 + SIGINT).
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

void installInterruptHandlers();
bool interruptRequested();
// Throws Interrupted once a stop was requested.
void throwIfInterrupted();

}  // namespace lightnav
