#include "lightnav/render/rawlog_probe.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <mrpt/obs/CObservation3DRangeScan.h>

#include "lightnav/common/error.h"
#include "lightnav/common/interrupt.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_reader.h"

namespace lightnav::render {
namespace {

constexpr int kRejected = 2;  // the child's exit code for a clean lightnav::Error (message on the pipe)

// The child: the whole read, then _exit (no atexit handlers, no flushing of the parent's buffers).
[[noreturn]] void readInChild(const std::string& path, int messageFd) {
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
