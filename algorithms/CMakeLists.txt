# The algorithm core: Eigen and the standard library only, no I/O, no heap after construction.
# One static library per area (each area's CMakeLists defines its own), gathered into the
# interface target fidseek::algorithms.
# EIGEN_RUNTIME_NO_MALLOC is public so any caller (tests, the control loop) can forbid Eigen's
# heap with Eigen::internal::set_is_malloc_allowed(false) and have a stray allocation assert.
add_library(fidseek_algorithms_common STATIC common/version.cpp)
target_include_directories(fidseek_algorithms_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_algorithms_common PUBLIC Eigen3::Eigen PRIVATE fidseek::warnings)
target_compile_definitions(fidseek_algorithms_common PUBLIC EIGEN_RUNTIME_NO_MALLOC)
set_source_files_properties(common/version.cpp PROPERTIES COMPILE_DEFINITIONS FIDSEEK_VERSION="${PROJECT_VERSION}")

add_library(fidseek_algorithms INTERFACE)
add_library(fidseek::algorithms ALIAS fidseek_algorithms)
target_link_libraries(fidseek_algorithms INTERFACE fidseek_algorithms_common)

# fidseek_add_algorithm_library(name sources... [DEPENDS libs...]): one area of the core.
function(fidseek_add_algorithm_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC fidseek_algorithms_common ${ARG_DEPENDS} PRIVATE fidseek::warnings)
  target_link_libraries(fidseek_algorithms INTERFACE ${name})
endfunction()

add_subdirectory(estimation)
add_subdirectory(search)
add_subdirectory(kinematics)
add_subdirectory(mission)
