#include "lightnav/common/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace lightnav {
namespace {

std::atomic<int> requests{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void onStopSignal(int) {
  if (requests.fetch_add(1) > 0) _exit(130);  // the second signal: stop now
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interruptRequested() { return requests.load() > 0; }

void throwIfInterrupted() {
  if (interruptRequested()) throw Interrupted();
}

}  // namespace lightnav
