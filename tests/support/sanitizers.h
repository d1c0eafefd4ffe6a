#pragma once
// Long drives that, under AddressSanitizer + UndefinedBehaviorSanitizer, repeat code paths shorter
// tests of the same suite already cover there, at three to five times their Release time: they skip
// in that build so that CI stays within its time; the Release suite runs them (CI runs both).
#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define LIGHTNAV_SKIP_UNDER_ASAN(why) \
  GTEST_SKIP() << "skipped under AddressSanitizer (" << why << "); the Release suite runs it"
#else
#define LIGHTNAV_SKIP_UNDER_ASAN(why) static_cast<void>(0)
#endif
