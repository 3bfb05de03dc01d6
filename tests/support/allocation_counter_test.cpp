#include "tests/support/allocation_counter.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <memory>
#include <vector>

using fidseek::test::AllocationGuard;
using fidseek::test::count_allocations;

SCENARIO("the allocation hook sees a deliberate heap allocation") {
  GIVEN("code that allocates twice through operator new") {
    int value = 0;
    std::size_t length = 0;
    const std::size_t allocations = count_allocations([&] {
      const auto owned = std::make_unique<int>(42);
      const std::vector<double> grown(16, 1.0);
      value = *owned;
      length = grown.size();
    });
    THEN("the hook counts both allocations") {
      REQUIRE(value == 42);
      REQUIRE(length == 16);
      REQUIRE(allocations == 2);
    }
  }
  GIVEN("fixed-size Eigen arithmetic") {
    double corner = 0.0;
    const std::size_t allocations = count_allocations([&] {
      const Eigen::Matrix4d a = Eigen::Matrix4d::Identity() * 2.0;
      const Eigen::Matrix4d b = a * a.transpose();
      corner = b(0, 0);
    });
    THEN("nothing is allocated") {
      REQUIRE(corner == 4.0);
      REQUIRE(allocations == 0);
    }
  }
  GIVEN("a guard is alive") {
    bool allowed_inside = true;
    {
      AllocationGuard guard;
      allowed_inside = Eigen::internal::is_malloc_allowed();
    }
    THEN("Eigen's heap is forbidden inside it and allowed again after it") {
      REQUIRE_FALSE(allowed_inside);
      REQUIRE(Eigen::internal::is_malloc_allowed());
    }
  }
}
