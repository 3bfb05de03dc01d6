# Every dependency is a Debian package (toolchain/install-deps.sh installs them), found the CMake
# way. Header-only libraries (CLI11, toml++) are found by header so a cross build, which shares
# /usr/include with the host, finds them without a per-architecture package.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# A static firmware needs the .a of every C library it links: Debian ships them in the same -dev
# packages, so look for those first.
if(FIDSEEK_STATIC)
  set(CMAKE_FIND_LIBRARY_SUFFIXES .a)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)
# ncursesw (wide characters, for line drawing) with its terminfo library tinfo.
pkg_check_modules(NCURSESW REQUIRED IMPORTED_TARGET ncursesw)
add_library(fidseek::curses ALIAS PkgConfig::NCURSESW)

find_path(FIDSEEK_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
add_library(fidseek_toml INTERFACE)
target_include_directories(fidseek_toml SYSTEM INTERFACE ${FIDSEEK_TOMLPP_INCLUDE_DIR})
# Header-only mode: Debian's libtomlplusplus.so has no static twin and no cross build.
target_compile_definitions(fidseek_toml INTERFACE TOML_HEADER_ONLY=1 TOML_EXCEPTIONS=1)
add_library(fidseek::toml ALIAS fidseek_toml)

find_path(FIDSEEK_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
add_library(fidseek_cli11 INTERFACE)
target_include_directories(fidseek_cli11 SYSTEM INTERFACE ${FIDSEEK_CLI11_INCLUDE_DIR})
add_library(fidseek::cli11 ALIAS fidseek_cli11)

if(BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
endif()
if(FIDSEEK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
