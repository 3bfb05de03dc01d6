#include "firmware/quantile_histogram.hpp"

#include <catch2/catch.hpp>

using fidseek::firmware::QuantileHistogram;

// Ten bins of width 1: bin k holds [k, k + 1). Values sit mid-bin so no rounding is involved.
// Nearest rank: the q-quantile of n samples is the ceil(q n)-th smallest, reported as the upper
// edge of its bin, never above the largest sample.
SCENARIO("nearest-rank quantiles from a fixed histogram, by hand") {
  QuantileHistogram<10> h(1.0);
  GIVEN("no samples") {
    THEN("every quantile is 0") {
      CHECK(h.quantile(0.5) == 0.0);
      CHECK(h.count() == 0);
    }
  }
  GIVEN("one sample in each bin: 0.5, 1.5, ..., 9.5") {
    for (int k = 0; k < 10; ++k) {
      h.add(k + 0.5);
    }
    THEN("p10 is the 1st (0.5 -> edge 1), p50 the 5th (4.5 -> 5), p55 the 6th (5.5 -> 6)") {
      CHECK(h.quantile(0.10) == 1.0);
      CHECK(h.quantile(0.50) == 5.0);
      CHECK(h.quantile(0.55) == 6.0);
    }
    THEN("p99 is the 10th, 9.5, whose bin edge 10 is capped at the maximum 9.5") {
      CHECK(h.quantile(0.99) == 9.5);
      CHECK(h.quantile(1.0) == 9.5);
      CHECK(h.max() == 9.5);
    }
  }
  GIVEN("990 samples of 0.2 and 10 of 7.3") {
    for (int i = 0; i < 990; ++i) {
      h.add(0.2);
    }
    for (int i = 0; i < 10; ++i) {
      h.add(7.3);
    }
    THEN("p99 is the 990th sample (0.2 -> edge 1), p99.5 the 995th (7.3, capped at 7.3)") {
      CHECK(h.quantile(0.99) == 1.0);
      CHECK(h.quantile(0.995) == 7.3);
      CHECK(h.quantile(0.5) == 1.0);
    }
  }
  GIVEN("samples beyond the range (10): 2.5, 25 and 40") {
    h.add(2.5);
    h.add(25.0);
    h.add(40.0);
    THEN("a rank in the overflow is reported as the exact maximum") {
      CHECK(h.overflow() == 2);
      CHECK(h.quantile(0.34) == 40.0);  // rank 2: 25, only the maximum 40 is known
      CHECK(h.quantile(0.33) == 3.0);   // rank 1: 2.5 -> edge 3
      CHECK(h.quantile(1.0) == 40.0);
    }
  }
  GIVEN("a negative sample") {
    h.add(-3.0);
    THEN("it counts as 0") {
      CHECK(h.quantile(1.0) == 0.0);
      CHECK(h.count() == 1);
    }
  }
  GIVEN("samples, then a reset") {
    h.add(4.5);
    h.reset();
    h.add(1.5);
    THEN("only the new sample is seen") {
      CHECK(h.count() == 1);
      CHECK(h.quantile(0.5) == 1.5);
    }
  }
}
