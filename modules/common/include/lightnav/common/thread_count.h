#pragma once
// The `threads` settings' convention: a positive count is taken as given, 0 means one thread per
// hardware thread of this machine.
#include <algorithm>
#include <thread>

namespace lightnav {

inline int threadsOrCores(int configured) {
  return configured > 0 ? configured : int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace lightnav
