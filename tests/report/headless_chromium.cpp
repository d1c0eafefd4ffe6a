#include "headless_chromium.h"

#include <cstdlib>

#include "cli_runner.h"

namespace lightnav::testutil {

bool chromiumInstalled() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

// A hung browser is killed after 60 s; --no-sandbox because CI runs as root;
// --disable-dev-shm-usage because containers often have a tiny /dev/shm.
std::string renderedDom(const std::string& page, const std::string& work, const std::string& query) {
  const std::string dom = work + "/dom.html";
  const std::string cmd = "timeout -k 5 60 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
                          "--user-data-dir='" + work + "/profile' --dump-dom 'file://" + page + query + "' >'" + dom +
                          "' 2>'" + work + "/chromium.err' </dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << cmd << "\n" << readFile(work + "/chromium.err");
  return readFile(dom);
}

}  // namespace lightnav::testutil
