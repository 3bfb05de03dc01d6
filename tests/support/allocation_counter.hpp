#pragma once
// Counts every call into the global operator new of the test binary (replaced in
// allocation_counter.cpp). Tests wrap the code under test in an AllocationGuard and check that
// nothing was allocated; Eigen's own heap is additionally forbidden through
// EIGEN_RUNTIME_NO_MALLOC while a guard is alive.

#include <cstddef>

namespace fidseek::test {

// Number of operator new / new[] calls (all overloads) since the program started.
std::size_t allocation_count();

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;

  // Allocations made since this guard was constructed.
  [[nodiscard]] std::size_t allocations() const;

 private:
  std::size_t start_;
  bool eigen_was_allowed_;
};

// Runs `work` under an AllocationGuard and returns how many allocations it made. Keep Catch2's
// macros outside `work`: Catch itself allocates when it enters a section or records an assertion.
template <typename Work>
std::size_t count_allocations(Work&& work) {
  AllocationGuard guard;
  work();
  return guard.allocations();
}

}  // namespace fidseek::test
