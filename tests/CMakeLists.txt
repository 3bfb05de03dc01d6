# Catch2 unit and integration tests. Every test binary links the counting operator new of
# tests/support, so any test can prove a path allocation-free with an AllocationGuard.
add_library(fidseek_test_support STATIC support/allocation_counter.cpp support/catch_main.cpp)
target_include_directories(fidseek_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_test_support PUBLIC Catch2::Catch2 Eigen3::Eigen PRIVATE fidseek::warnings)
target_compile_definitions(fidseek_test_support PUBLIC EIGEN_RUNTIME_NO_MALLOC)
# Catch2's runner pulls in libstdc++'s <regex>; GCC 12 at -O1 with ASan (host-debug) reports a
# std::function member inside it as maybe-uninitialized: a known GCC 12 false positive in the
# system header, not in our code. Only this file, only that warning.
set_source_files_properties(support/catch_main.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# fidseek_add_test(NAME name SOURCES ... LIBS ...): one Catch2 binary, its cases discovered by ctest.
function(fidseek_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE fidseek_test_support ${ARG_LIBS} fidseek::warnings)
  if(CMAKE_CROSSCOMPILING)
    # Static test binaries run under qemu-user with no sysroot lookup.
    target_link_options(${ARG_NAME} PRIVATE -static)
  endif()
  catch_discover_tests(${ARG_NAME} TEST_PREFIX "${ARG_NAME}: " PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)
add_subdirectory(algorithms)
add_subdirectory(drivers)
add_subdirectory(firmware)
add_subdirectory(toml_input)
add_subdirectory(fuzz)
add_subdirectory(replay)
add_subdirectory(console)
add_subdirectory(deploy)
if(FIDSEEK_BUILD_SIMULATOR)
  add_subdirectory(simulation)
  add_subdirectory(integration)
  add_subdirectory(e2e)
endif()
if(FIDSEEK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
