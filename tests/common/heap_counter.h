// Counts the process's heap allocations, so a test can prove that a steady-state path
// allocates nothing (STYLE.md; Ceres's TinySolver test does the same).
//
// Compiling heap_counter.cc into a test binary replaces, for the whole binary:
//  - operator new / new[] (they count, then call malloc) and the matching deletes;
//  - malloc, calloc and realloc (they count, then call glibc's __libc_* versions), except under
//    AddressSanitizer, which owns malloc: there only operator new is counted.
// Eigen's aligned_malloc and most of TBB end in malloc, std containers in operator new. The
// counters only count, so the binary's other tests do not notice.
#pragma once

namespace aura::testing_heap {

// True when the malloc family is counted too (not under AddressSanitizer).
bool CountsMalloc();

// Allocations so far in the process (operator new calls plus, when counted, malloc family
// calls; an operator new that ends in malloc counts twice).
long Allocations();

// Allocations since construction.
class AllocationCounter {
 public:
  AllocationCounter() : start_(Allocations()) {}
  long count() const { return Allocations() - start_; }

 private:
  long start_;
};

}  // namespace aura::testing_heap
