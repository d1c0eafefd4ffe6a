#include "lightnav/common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <ftw.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lightnav/common/error.h"

namespace lightnav {

std::string temporaryPathFor(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void commitTemporaryFile(const std::string& tmpPath, const std::string& path) {
  if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmpPath.c_str());
    throw Error(path + ": cannot write: " + why);
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = temporaryPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot write: " + std::strerror(errno));
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw Error(path + ": cannot write (disk full?)");
    }
  }
  commitTemporaryFile(tmp, path);
}

void makeDirectories(const std::string& path) {
  if (path.empty()) return;
  std::string cur;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = path.find('/', pos + 1);
    cur = path.substr(0, pos);
    if (cur.empty()) continue;
    if (::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST)
      throw Error(path + ": cannot create directory: " + std::strerror(errno));
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw Error(path + ": cannot create directory: a file of that name exists");
}

namespace {
int removeEntry(const char* path, const struct stat*, int, struct FTW*) { return ::remove(path); }
}  // namespace

void removeTree(const std::string& path) {
  ::nftw(path.c_str(), removeEntry, 16, FTW_DEPTH | FTW_PHYS);
}

void readWholeFile(const std::string& path, std::string& content) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(path + ": cannot open: no such file");
  if (!S_ISREG(st.st_mode)) throw Error(path + ": cannot open: not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open: permission denied or unreadable");
  // One read of the size stat gave, then whatever a growing file or one reporting size 0 still has.
  content.resize(std::size_t(st.st_size));
  in.read(content.data(), std::streamsize(content.size()));
  content.resize(std::size_t(in.gcount()));
  char rest[65536];
  while (in) {
    in.read(rest, sizeof rest);
    content.append(rest, std::size_t(in.gcount()));
  }
  if (in.bad()) throw Error(path + ": cannot read");
}

std::string readWholeFile(const std::string& path) {
  std::string content;
  readWholeFile(path, content);
  return content;
}

std::string joinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

}  // namespace lightnav
