#pragma once
// report.html rendered by headless Chromium (--dump-dom: the DOM after the load event and its
// scripts), for the tests that check what a browser shows. They skip, with a message, when chromium
// is not installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <string>

namespace lightnav::testutil {

bool chromiumInstalled();

// The DOM of `page` (a file path; `query` is appended to its URL, e.g. "?t=2.5") after its scripts
// ran. `work` holds the browser profile (one per test, so tests may run in parallel).
std::string renderedDom(const std::string& page, const std::string& work, const std::string& query = "");

}  // namespace lightnav::testutil

#define SKIP_WITHOUT_CHROMIUM()                                                                          \
  if (!lightnav::testutil::chromiumInstalled())                                                          \
  GTEST_SKIP() << "chromium is not installed: the headless report check did not run "                    \
                  "(apt-get install chromium chromium-driver, as scripts/setup.sh does)"
