#include "tests/common/heap_counter.h"

#include <dlfcn.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
constinit std::atomic<long> g_allocations{0};
constinit std::atomic<long> g_tbb_allocations{0};

// Set while this thread is inside TBB's allocator, whose own malloc calls are its allocation.
constinit thread_local bool t_in_tbb = false;

void Count() {
  if (!t_in_tbb) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

void* CountedNew(std::size_t size) {
  Count();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

void* CountedAlignedNew(std::size_t size, std::align_val_t align) {
  Count();
  const auto a = static_cast<std::size_t>(align);
  // aligned_alloc wants a non-zero size that is a multiple of the alignment.
  const std::size_t rounded = size == 0 ? a : (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

// Out of line in their own translation unit, so the compiler never pairs an inlined
// operator new with a free() it can see (GCC's -Wmismatched-new-delete).
void* operator new(std::size_t size) { return CountedNew(size); }
void* operator new[](std::size_t size) { return CountedNew(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  Count();
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  Count();
  return std::malloc(size ? size : 1);
}
void* operator new(std::size_t size, std::align_val_t align) {
  return CountedAlignedNew(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return CountedAlignedNew(size, align);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if defined(__SANITIZE_ADDRESS__)
#define AURA_COUNT_MALLOC 0
#else
#define AURA_COUNT_MALLOC 1
// glibc allows replacing malloc; these forward to its own implementation.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  Count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  Count();
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  Count();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t align, std::size_t n) {
  Count();
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  Count();
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  Count();
  void* p = __libc_memalign(align, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif

// oneTBB's allocation entry points (exported by libtbb.so.12, which calls them through its
// PLT, so the executable's definitions take precedence): count, then forward to libtbb's.
namespace tbb::detail::r1 {
namespace {
// Counts one TBB allocation and runs `allocate` (libtbb's) without counting inside it.
template <typename F>
void* CountTbb(F allocate) {
  Count();
  g_tbb_allocations.fetch_add(1, std::memory_order_relaxed);
  t_in_tbb = true;
  void* p = allocate();
  t_in_tbb = false;
  return p;
}
}  // namespace

void* cache_aligned_allocate(std::size_t size) {
  using Fn = void*(std::size_t);
  static Fn* next =
      reinterpret_cast<Fn*>(dlsym(RTLD_NEXT, "_ZN3tbb6detail2r122cache_aligned_allocateEm"));
  return CountTbb([&] { return next(size); });
}

void* allocate_memory(std::size_t size) {
  using Fn = void*(std::size_t);
  static Fn* next = reinterpret_cast<Fn*>(dlsym(RTLD_NEXT, "_ZN3tbb6detail2r115allocate_memoryEm"));
  return CountTbb([&] { return next(size); });
}
}  // namespace tbb::detail::r1

namespace aura::testing_heap {

bool CountsMalloc() { return AURA_COUNT_MALLOC != 0; }

long Allocations() { return g_allocations.load(std::memory_order_relaxed); }

long TbbAllocations() { return g_tbb_allocations.load(std::memory_order_relaxed); }

}  // namespace aura::testing_heap
