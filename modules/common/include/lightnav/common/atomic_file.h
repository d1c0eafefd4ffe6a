#pragma once
// Output files are written under a temporary name in the same directory and renamed into place when
// complete, so a reader (or an interrupted run) never sees a half-written file.
#include <string>

namespace lightnav {

// Writes `content` to `path` atomically. Throws Error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

// The temporary name writeFileAtomically and other writers use for `path` ("<path>.tmp-<pid>").
std::string temporaryPathFor(const std::string& path);

// Renames a completed temporary file onto `path`. Throws Error on failure.
void commitTemporaryFile(const std::string& tmpPath, const std::string& path);

// Creates a directory and its parents (mkdir -p). Throws Error naming the path on failure.
void makeDirectories(const std::string& path);

// Removes a file or a directory tree (no error if it does not exist).
void removeTree(const std::string& path);

// The whole content of a regular file. Throws Error "PATH: cannot open: why" otherwise.
std::string readWholeFile(const std::string& path);
// The same into `content`, reusing its capacity (per-frame reads: no fresh buffer each time).
void readWholeFile(const std::string& path, std::string& content);

// Joins two path parts with one '/'.
std::string joinPath(const std::string& dir, const std::string& name);

}  // namespace lightnav
