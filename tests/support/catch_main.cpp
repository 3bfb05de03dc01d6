// The one translation unit that builds Catch2's main (Catch2 2.13 is a single header).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
