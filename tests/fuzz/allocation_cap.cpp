// Linked into fuzz_rawlog: a memory budget, as on a small robot computer or under `ulimit -v`. An
// allocation fails with std::bad_alloc when it alone exceeds 256 MiB or when it would take the bytes
// the current input holds live through operator new and mrpt::aligned_malloc past 1 GiB (small ones:
// 1 GiB + 16 MiB), or past 262,144 live blocks; under AddressSanitizer malloc also returns null above
// 256 MiB (so OpenCV's cv::Mat::create throws cv::Exception). libFuzzer's memory limit then never
// trips on what an input merely declares.
//
// Why: MRPT's deserialisation sizes strings, vectors, matrices and images from the counts the file
// declares and allocates (strings and vectors zero-filled) before reading the data, so a damaged
// rawlog of a few KB can ask for gigabytes, in one allocation or in several (a 2.7 KB input: 2.4 GB)
// before the read runs short. Outside the sanitizers an allocation either fails (bad_alloc,
// cv::Exception), which RawlogReader reports as lightnav::Error, or succeeds for a moment and the
// short read is reported. AddressSanitizer's operator new never throws (it reports out-of-memory and
// aborts) and libFuzzer stops at its memory limit, so without a budget fuzzing would stop at the
// first such input instead of checking that the rejection path itself is clean (no leak, no crash).
//
// mrpt::aligned_malloc / aligned_free (MRPT's matrices and aligned vectors) are replaced in this
// program too, and the replacement throws std::bad_alloc instead of returning null: MRPT 2.5's
// aligned allocator hands a null pointer to std::vector, which then writes through it, so a damaged
// rawlog declaring a huge range image crashes any MRPT program (lightnav track and export-tum too:
// SIGSEGV), and lightnav cannot see the declared size before MRPT allocates. Throwing emulates the
// MRPT fix so that fuzzing goes on past that known defect ("Bugs found" in docs/RELIABILITY.md).
//
// The budget is per input: LLVMFuzzerTestOneInput calls startInputBudget() (allocation_cap.h) first,
// which takes what is live then as the baseline, and only what is live above it counts. MRPT keeps
// memory across inputs (its range-image pool; allocations made while an exception unwinds are exempt
// from the budget and may be what the pool keeps), so a budget over everything live would, after a
// few damaged inputs, refuse a later input's every allocation, the reader's error message included:
// a std::bad_alloc out of the reader's error path, std::terminate, a crash that says nothing about
// that input.
#include "allocation_cap.h"

#include <malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>

namespace {

constexpr std::size_t kMaxAllocation = std::size_t(256) << 20;
constexpr std::size_t kMaxLive = std::size_t(1) << 30;
// A damaged count that MRPT allocates in many small blocks (CSensoryFrame's std::deque::resize: 512
// bytes each) fails at this many live blocks (128 MiB of them, under a second) instead of after 1 GiB
// (seconds of page faults). A real rawlog's observations live in a few thousand blocks.
constexpr std::size_t kMaxLiveBlocks = std::size_t(1) << 18;
// Small allocations (up to 64 KiB) may take the live bytes 16 MiB past the budget. An error path
// allocates a little before anything is freed (MRPT's exceptions record the call stack when they are
// made; the reader composes its message outside its try); an input whose large allocations stopped a
// few KB short of the budget would otherwise see those refused too, and the std::bad_alloc is then
// std::terminate (seen: out of the constructor of an MRPT exception in MRPT's deserialisation) or
// escapes the reader, not the rejection being tested. A real computer whose allocation of a declared
// size fails still has room for them. Floods of small blocks stay bounded by the block count.
constexpr std::size_t kSmallAllocation = std::size_t(64) << 10;
constexpr std::size_t kSmallReserve = std::size_t(16) << 20;
std::atomic<std::size_t> live{0};        // usable bytes of the blocks handed out below, not yet freed
std::atomic<std::size_t> liveBlocks{0};  // how many of them
std::atomic<std::size_t> baseLive{0};    // live and liveBlocks when the current input started
std::atomic<std::size_t> baseBlocks{0};

// How far `now` is above `base` (0 below it: the input may free what earlier inputs left).
std::size_t above(const std::atomic<std::size_t>& now, const std::atomic<std::size_t>& base) {
  const std::size_t n = now.load(std::memory_order_relaxed), b = base.load(std::memory_order_relaxed);
  return n > b ? n - b : 0;
}

bool overBudget(std::size_t n) {
  if (n > kMaxAllocation) return true;
  // While an exception unwinds, destructors run, and some of MRPT's allocate (the range-image pool of
  // ~CObservation3DRangeScan): a throw there would be std::terminate, a memory budget cannot mean that.
  if (std::uncaught_exceptions() > 0) return false;
  const std::size_t maxLive = kMaxLive + (n <= kSmallAllocation ? kSmallReserve : 0);
  return above(live, baseLive) + n > maxLive || above(liveBlocks, baseBlocks) >= kMaxLiveBlocks;
}

void* allocate(std::size_t n, std::size_t align) {
  if (overBudget(n)) throw std::bad_alloc();
  if (n == 0) n = 1;
  void* p = nullptr;
  if (align <= alignof(std::max_align_t)) p = std::malloc(n);
  else if (::posix_memalign(&p, align, n) != 0) p = nullptr;
  if (!p) throw std::bad_alloc();
  live.fetch_add(::malloc_usable_size(p), std::memory_order_relaxed);
  liveBlocks.fetch_add(1, std::memory_order_relaxed);
  return p;
}
void* allocateNoThrow(std::size_t n, std::size_t align) noexcept {
  try {
    return allocate(n, align);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void release(void* p) noexcept {
  if (!p) return;
  live.fetch_sub(::malloc_usable_size(p), std::memory_order_relaxed);
  liveBlocks.fetch_sub(1, std::memory_order_relaxed);
  std::free(p);
}

}  // namespace

void lightnav::fuzz::startInputBudget() noexcept {
  baseLive.store(live.load(std::memory_order_relaxed), std::memory_order_relaxed);
  baseBlocks.store(liveBlocks.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

void* operator new(std::size_t n) { return allocate(n, 0); }
void* operator new[](std::size_t n) { return allocate(n, 0); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocateNoThrow(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocateNoThrow(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocateNoThrow(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocateNoThrow(n, std::size_t(a)); }

namespace mrpt {
// The MRPT 2.5 definitions (libmrpt-core): aligned_malloc rounds the size up to a multiple of the
// alignment and calls aligned_alloc, aligned_free calls free. These do the same within the budget and
// throw where aligned_alloc would return null.
void* aligned_malloc(std::size_t size, std::size_t alignment) {
  if (alignment != 0 && size % alignment != 0) size = (size / alignment + 1) * alignment;
  return allocate(size, alignment);
}
void* aligned_calloc(std::size_t bytes, std::size_t alignment) {
  void* p = aligned_malloc(bytes, alignment);
  std::memset(p, 0, bytes);
  return p;
}
void aligned_free(void* p) { release(p); }
}  // namespace mrpt

void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }

// AddressSanitizer's defaults for this program (ASAN_OPTIONS adds to them): malloc above 256 MiB
// returns null instead of aborting.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1:max_allocation_size_mb=256"; }

// LeakSanitizer's suppressions for this program: known MRPT 2.5 leaks on its error paths, not
// lightnav's ("Bugs found" in docs/RELIABILITY.md): libjpeg's decompressor abandoned when
// jpeg_error_handler.cpp throws, and the pixel-label object TPixelLabelInfoBase::readAndBuildFromStream
// allocates and drops when its read fails.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libjpeg.so\nleak:TPixelLabelInfoBase::readAndBuildFromStream\n";
}
