#include "firmware/cycle_statistics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using Catch::Matchers::WithinAbs;
using fidseek::firmware::CycleStatistics;
using fidseek::firmware::RunningStatistics;

SCENARIO("running statistics of a textbook sample") {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, population variance 4, standard deviation 2.
  RunningStatistics s;
  for (const double x : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) {
    s.add(x);
  }
  CHECK(s.count() == 8);
  CHECK_THAT(s.mean(), WithinAbs(5.0, 1e-15));
  CHECK_THAT(s.variance(), WithinAbs(4.0, 1e-14));
  CHECK_THAT(s.stddev(), WithinAbs(2.0, 1e-14));
  CHECK(s.min() == 2.0);
  CHECK(s.max() == 9.0);
  CHECK(s.last() == 9.0);
}

SCENARIO("period, jitter, latency, work and overruns of four hand-timed cycles") {
  GIVEN("a 10 ms loop whose cycles were due at 0, 10, 20, 30 ms") {
    CycleStatistics s(0.010);
    // woke:  0.2, 10.1, 21.5, 30.1 ms;  work: 1, 2, 12, 0.5 ms
    s.record(0.000, 0.0002, 0.0012);
    s.record(0.010, 0.0101, 0.0121);
    s.record(0.020, 0.0215, 0.0335);  // ends after the next cycle was due (30 ms): an overrun
    s.record(0.030, 0.0301, 0.0306);
    THEN("the periods are 9.9, 11.4 and 8.6 ms") {
      CHECK(s.cycles() == 4);
      CHECK(s.period().count() == 3);
      CHECK_THAT(s.period().mean(), WithinAbs(0.0299 / 3.0, 1e-12));
      CHECK_THAT(s.period().min(), WithinAbs(0.0086, 1e-12));
      CHECK_THAT(s.period().max(), WithinAbs(0.0114, 1e-12));
    }
    THEN("jitter: deviations -0.1, +1.4, -1.4 ms from 10 ms") {
      // rms = sqrt((0.01 + 1.96 + 1.96) / 3) ms = sqrt(1.31) ms
      CHECK_THAT(s.jitter_rms(), WithinAbs(std::sqrt(1.31) * 1e-3, 1e-12));
      CHECK_THAT(s.jitter_max(), WithinAbs(0.0014, 1e-12));
    }
    THEN("jitter quantiles of {0.1, 1.4, 1.4} ms: p50 is the 2nd, p99 the 3rd, both 1.4 ms") {
      // Rounded up to the 10 us bin's edge, then capped at the largest deviation: 1.4 ms.
      CHECK_THAT(s.jitter_quantile(0.5), WithinAbs(0.0014, 1e-12));
      CHECK_THAT(s.jitter_quantile(0.99), WithinAbs(0.0014, 1e-12));
      // p33 is the 1st, 0.1 ms: within one bin above it.
      CHECK(s.jitter_quantile(0.33) >= 0.0001 - 1e-12);
      CHECK(s.jitter_quantile(0.33) <= 0.0001 + CycleStatistics::kJitterBinWidth + 1e-12);
    }
    THEN("latency 0.2, 0.1, 1.5, 0.1 ms; work 1, 2, 12, 0.5 ms; one overrun") {
      CHECK_THAT(s.latency().mean(), WithinAbs(0.0019 / 4.0, 1e-12));
      CHECK_THAT(s.latency().max(), WithinAbs(0.0015, 1e-12));
      CHECK_THAT(s.work().mean(), WithinAbs(0.0155 / 4.0, 1e-12));
      CHECK_THAT(s.work().max(), WithinAbs(0.012, 1e-12));
      CHECK(s.overruns() == 1);
    }
  }
  GIVEN("a single cycle") {
    CycleStatistics s(0.010);
    s.record(1.0, 1.001, 1.002);
    THEN("there is no period yet, and no jitter") {
      CHECK(s.period().count() == 0);
      CHECK(s.jitter_rms() == 0.0);
      CHECK(s.jitter_max() == 0.0);
      CHECK(s.jitter_quantile(0.99) == 0.0);
    }
  }
}
