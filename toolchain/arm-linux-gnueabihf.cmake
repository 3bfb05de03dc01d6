# Cross build for the onboard computer (armhf) with Debian's cross compiler and multiarch -dev
# packages (toolchain/install-deps.sh cross). Tests run under qemu-arm, so ctest works as on the host.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
# GCC's armhf note "parameter passing for argument of type ... changed in GCC 7.1" (-Wpsabi)
# warns of linking against code built by GCC before 7.1. Every object of the static binary is
# built here by one compiler, so the note (54 of them in a build, on std::vector iterators)
# says nothing about this build and only hides real diagnostics in the log.
set(CMAKE_C_FLAGS_INIT "-Wno-psabi")
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

# Multiarch: libraries live in /usr/lib/arm-linux-gnueabihf, headers are shared under /usr/include.
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/arm-linux-gnueabihf/pkgconfig:/usr/share/pkgconfig")

# Static binaries carry their own libc, so qemu needs no sysroot; -L is harmless either way.
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-arm;-L;/usr/arm-linux-gnueabihf")
