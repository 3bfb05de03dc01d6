# Warnings as errors for every fidseek target; third-party headers come in as SYSTEM includes.
add_library(fidseek_warnings INTERFACE)
target_compile_options(fidseek_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror
  -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wformat-truncation=1 -Wimplicit-fallthrough -Wmisleading-indentation)
add_library(fidseek::warnings ALIAS fidseek_warnings)

# No fused multiply-add contraction: aarch64 GCC fuses by default and then rounds differently
# from x86-64, so a run logged on the robot would not replay bit for bit on the host.
add_compile_options(-ffp-contract=off)

if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # The fuzz preset's clang does not know some of GCC's warning flags above.
  target_compile_options(fidseek_warnings INTERFACE -Wno-unknown-warning-option)
endif()
if(FIDSEEK_FUZZ)
  # Coverage feedback for libFuzzer in every library a fuzz target links.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FIDSEEK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
