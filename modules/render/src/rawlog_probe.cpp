#include "lightnav/render/rawlog_probe.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mrpt/obs/CObservation3DRangeScan.h>

#include "lightnav/common/error.h"
#include "lightnav/common/interrupt.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_reader.h"

namespace lightnav::render {
namespace {

constexpr int kRejected = 2;  // the child's exit code for a clean lightnav::Error (message on the pipe)

// How much more address space the test read may take than the process already has: reading goes
// one object at a time, and one observation of a camera frame needs a few MB (1 GiB: hundreds of
// frames at once).
constexpr std::size_t kReadHeadroom = std::size_t(1) << 30;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Caps the child's address space at its present size plus kReadHeadroom. Why: MRPT sizes containers
// from the counts a file declares before reading them (a damaged sensory frame: gigabytes of deque
// nodes, 25 s and 3 GB before the short read showed); under the cap that allocation fails at once
// and the file is rejected as damaged. Not under AddressSanitizer, whose reserved shadow memory
// already exceeds any such cap.
void capAddressSpace() {
  if (kAddressSanitizer) return;
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  if (!(statm >> pages)) return;
  const std::size_t present = pages * std::size_t(::sysconf(_SC_PAGESIZE));
  const rlimit cap{present + kReadHeadroom, present + kReadHeadroom};
  ::setrlimit(RLIMIT_AS, &cap);
}

// The child: the whole read, then _exit (no atexit handlers, no flushing of the parent's buffers).
[[noreturn]] void readInChild(const std::string& path, int messageFd) {
  capAddressSpace();
  const int devNull = ::open("/dev/null", O_WRONLY);
  if (devNull >= 0) {
    ::dup2(devNull, STDOUT_FILENO);
    ::dup2(devNull, STDERR_FILENO);
  }
  std::string message;
  int code = 0;
  try {
    RawlogReader reader(path);
    std::size_t index = 0;
    while (const auto obs = reader.next()) {
      ++index;
      if (const auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs))
        frameFromObservation(*scan, path + ": observation " + std::to_string(index), 0.0);
    }
  } catch (const Error& e) {
    message = e.what();
    code = kRejected;
  } catch (const std::exception& e) {
    message = path + ": damaged rawlog: " + e.what();
    code = kRejected;
  }
  for (std::size_t done = 0; done < message.size();) {
    const ssize_t n = ::write(messageFd, message.data() + done, message.size() - done);
    if (n <= 0) break;
    done += std::size_t(n);
  }
  ::_exit(code);
}

std::string readAll(int fd) {
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) out.append(buf, std::size_t(n));
    else if (n < 0 && errno == EINTR) continue;
    else break;
  }
  return out;
}

}  // namespace

void probeRawlog(const std::string& path) {
  int fds[2];
  if (::pipe(fds) != 0) return;  // no test read possible: the caller's own read is all there is
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return;
  }
  if (pid == 0) {
    ::close(fds[0]);
    readInChild(path, fds[1]);
  }
  ::close(fds[1]);
  const std::string message = readAll(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status) && WEXITSTATUS(status) == kRejected && !message.empty()) throw Error(message);
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) {
    throwIfInterrupted();
    throw Interrupted();
  }
  const std::string how = WIFSIGNALED(status)
                              ? "crashed on it (" + std::string(::strsignal(WTERMSIG(status))) + ")"
                              : "ended the process on it (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  throw Error(path + ": damaged rawlog: MRPT's reader " + how + " in a test read");
}

}  // namespace lightnav::render
