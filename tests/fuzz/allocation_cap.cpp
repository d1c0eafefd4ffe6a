// Linked into fuzz_rawlog: no single allocation above 1 GiB succeeds. Global operator new/delete
// refuse it with std::bad_alloc, and under AddressSanitizer malloc returns null for it (so OpenCV's
// cv::Mat::create throws cv::Exception), as on a small robot computer or under a memory limit.
// mrpt::aligned_malloc (MRPT's matrices and aligned vectors) is replaced in this program by one that
// throws std::bad_alloc instead of returning null: see "Known limits" in docs/RELIABILITY.md. MRPT
// 2.5's aligned allocator hands a null pointer to std::vector, which then writes through it, so a
// damaged rawlog declaring a huge range image crashes any MRPT program (lightnav track and
// export-tum too: SIGSEGV); lightnav cannot see the declared size before MRPT allocates. The
// replacement emulates the MRPT fix (throw, as operator new does) so that fuzzing goes on past
// that known defect.
//
// Why: MRPT's deserialisation sizes strings, vectors, matrices and images (cv::Mat) from the counts
// the file declares and allocates them before reading the data, so a damaged rawlog can ask for
// gigabytes before the read runs short. Outside the sanitizers that allocation either fails
// (bad_alloc or cv::Exception), which RawlogReader reports as lightnav::Error, or succeeds
// transiently and the short read is reported. AddressSanitizer's own operator new never throws (it
// reports out-of-memory and aborts) and libFuzzer reports any malloc above its limit, so without
// this cap fuzzing would stop at the first such input instead of checking that the rejection path
// itself is clean (no leak, no crash). docs/RELIABILITY.md "Fuzzing" says more.
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kMaxAllocation = std::size_t(1) << 30;

void* allocate(std::size_t n, std::size_t align) {
  if (n > kMaxAllocation) throw std::bad_alloc();
  if (n == 0) n = 1;
  void* p = nullptr;
  if (align <= alignof(std::max_align_t)) p = std::malloc(n);
  else if (::posix_memalign(&p, align, n) != 0) p = nullptr;
  if (!p) throw std::bad_alloc();
  return p;
}
void* allocateNoThrow(std::size_t n, std::size_t align) noexcept {
  try {
    return allocate(n, align);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n, 0); }
void* operator new[](std::size_t n) { return allocate(n, 0); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocateNoThrow(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocateNoThrow(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocateNoThrow(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocateNoThrow(n, std::size_t(a)); }

namespace mrpt {
// The MRPT 2.5 definition (libmrpt-core) rounds the size up to a multiple of the alignment and calls
// aligned_alloc; this one does the same and throws where that returns null.
void* aligned_malloc(std::size_t size, std::size_t alignment) {
  if (size > kMaxAllocation) throw std::bad_alloc();
  if (alignment != 0 && size % alignment != 0) size = (size / alignment + 1) * alignment;
  void* p = ::aligned_alloc(alignment, size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace mrpt

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

// AddressSanitizer's defaults for this program (ASAN_OPTIONS adds to them): malloc above 1 GiB
// returns null instead of aborting.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1:max_allocation_size_mb=1024"; }
