#pragma once
// FUZZ_REQUIRE(condition, what): an invariant of a fuzz target. A broken one prints what and
// where, then aborts, so libFuzzer keeps the input as a crash and the replay test fails.

#include <cstdio>
#include <cstdlib>

#define FUZZ_REQUIRE(condition, what)                                                      \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "%s:%d: invariant broken: %s (%s)\n", __FILE__, __LINE__, what, \
                   #condition);                                                            \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)
