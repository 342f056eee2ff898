// Counts the process's heap allocations, so a test can prove that a steady-state path
// allocates nothing (as Ceres's TinySolver test does for its solver). It works in every
// build type: nothing here depends on assert.
//
// Compiling heap_counter.cc into a test binary replaces, for the whole binary:
//  - every operator new / new[] (plain, nothrow, over-aligned; they count, then call malloc or
//    aligned_alloc) and the matching deletes;
//  - malloc, calloc, realloc, aligned_alloc, posix_memalign and memalign (they count, then
//    call glibc's __libc_* versions), except under AddressSanitizer, which owns malloc: there
//    only operator new is counted;
//  - oneTBB's tbb::detail::r1::cache_aligned_allocate and allocate_memory, through which TBB
//    takes all its own memory (task pools, arenas, concurrent containers). TBB routes them to
//    tbbmalloc's scalable_malloc when libtbbmalloc is installed, which never reaches malloc,
//    so they are counted here, at TBB's entry points (libtbb calls them through its PLT).
// Eigen's aligned_malloc ends in malloc, std containers in operator new. The counters only
// count, so the binary's other tests do not notice.
#pragma once

namespace aura::testing_heap {

// True when the malloc family is counted too (not under AddressSanitizer).
bool CountsMalloc();

// Allocations so far in the process (operator new calls plus, when counted, malloc family
// calls and TBB's own allocations; an operator new that ends in malloc counts twice).
long Allocations();

// TBB's own allocations so far (a subset of Allocations(); the malloc calls TBB makes inside
// them, when tbbmalloc is missing, are not counted again).
long TbbAllocations();

// Allocations since construction: all of them, and TBB's own among them. A steady-state
// path whose parallel_for's tasks come from TBB's task pool allocates nothing there once the
// pool holds as many tasks as are ever in flight; on a loaded machine work stealing can split
// the work further and reach a new peak after any warm-up, so tests bound TBB's share over many
// frames (ExpectTbbPoolSettled) and require 0 of the rest.
class AllocationCounter {
 public:
  AllocationCounter() : start_(Allocations()), tbb_start_(TbbAllocations()) {}
  long count() const { return Allocations() - start_; }
  long tbb_count() const { return TbbAllocations() - tbb_start_; }
  long non_tbb_count() const { return count() - tbb_count(); }

 private:
  long start_;
  long tbb_start_;
};

// The TBB allocations of `frames` steady-state frames are pool growth, not a per-frame
// allocation: fewer than one every four frames.
inline bool TbbPoolSettled(long tbb_allocations, long frames) {
  return 4 * tbb_allocations < frames;
}

}  // namespace aura::testing_heap
