#pragma once
// Shared by the fuzz targets: a private scratch folder (one per process, so libFuzzer's -jobs and
// -workers never collide) and the small archive format the folder-reading targets take as input.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace lightnav::fuzz {

// An empty folder of this process under $TMPDIR (or /dev/shm when it exists: no disk I/O), made
// on first use and removed at exit.
class ScratchDir {
 public:
  static const std::string& path() {
    static ScratchDir dir;
    return dir.path_;
  }
  // Removes everything inside the folder (the folder stays).
  static void clear() {
    for (const auto& e : std::filesystem::directory_iterator(path())) std::filesystem::remove_all(e.path());
  }

 private:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string base = tmp && *tmp ? tmp : "/tmp";
    struct stat st {};
    if (!(tmp && *tmp) && ::stat("/dev/shm", &st) == 0 && S_ISDIR(st.st_mode)) base = "/dev/shm";
    std::string templ = base + "/lightnav_fuzz_XXXXXX";
    if (!::mkdtemp(templ.data())) std::abort();
    path_ = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string path_;
};

inline void writeFile(const std::string& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, std::streamsize(size));
}

// A folder as one input: entries "@@ NAME\n" followed by the file's bytes up to the next "\n@@ "
// (or the end). NAME is a relative path of [A-Za-z0-9._-] components ("rgb/1.png"), at most two
// deep; entries with other names are ignored. Returns (name, contents) in order.
inline std::vector<std::pair<std::string, std::string>> splitArchive(const std::string& in) {
  std::vector<std::size_t> starts;  // where each "@@ " header begins
  if (in.compare(0, 3, "@@ ") == 0) starts.push_back(0);
  for (auto p = in.find("\n@@ "); p != std::string::npos; p = in.find("\n@@ ", p + 1)) starts.push_back(p + 1);
  std::vector<std::pair<std::string, std::string>> files;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t eol = in.find('\n', starts[k] + 3);
    if (eol == std::string::npos) {
      files.emplace_back(in.substr(starts[k] + 3), std::string());
      break;
    }
    const std::size_t end = k + 1 < starts.size() ? starts[k + 1] - 1 : in.size();
    files.emplace_back(in.substr(starts[k] + 3, eol - starts[k] - 3), in.substr(eol + 1, end > eol ? end - eol - 1 : 0));
  }
  return files;
}

// True for "a", "a/b" with components of [A-Za-z0-9._-], not "." or "..", at most 64 characters.
inline bool safeRelativeName(const std::string& name) {
  if (name.empty() || name.size() > 64 || name.front() == '/' || name.back() == '/') return false;
  int slashes = 0;
  std::string part;
  for (std::size_t i = 0; i <= name.size(); ++i) {
    const char c = i < name.size() ? name[i] : '/';
    if (c == '/') {
      if (part.empty() || part == "." || part == ".." || ++slashes > 2) return false;
      part.clear();
    } else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
               c == '-') {
      part += c;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace lightnav::fuzz
