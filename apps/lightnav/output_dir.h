#pragma once
// Output folders: checked before any work starts (so bad input leaves nothing behind), created only
// when there is something complete to write.
#include <string>

namespace lightnav::cli {

// Throws Error if `dir` exists and is not a directory, or its nearest existing parent is not writable.
void checkOutputDirUsable(const std::string& dir);

}  // namespace lightnav::cli
