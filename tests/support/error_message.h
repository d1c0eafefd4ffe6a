#pragma once
// What the tests ask of a call that must fail: the one-line message of the lightnav::Error it throws.
// Header-only, on every test's include path (cmake/LightnavModule.cmake, lightnav_add_test).
#include <functional>
#include <string>

#include "lightnav/common/error.h"

namespace lightnav::test {

// The message of the lightnav::Error that `f` throws; "" if `f` returns. Any other exception passes
// through, so the test that expected an Error fails on it with its type.
inline std::string errorMessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace lightnav::test
