# The algorithm core: Eigen and the standard library only, no I/O, no heap after construction.
# EIGEN_RUNTIME_NO_MALLOC is public so any caller (tests, the control loop) can forbid Eigen's
# heap with Eigen::internal::set_is_malloc_allowed(false) and have a stray allocation assert.
add_library(fidseek_algorithms STATIC)
add_library(fidseek::algorithms ALIAS fidseek_algorithms)
target_include_directories(fidseek_algorithms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fidseek_algorithms PUBLIC Eigen3::Eigen PRIVATE fidseek::warnings)
target_compile_definitions(fidseek_algorithms PUBLIC EIGEN_RUNTIME_NO_MALLOC)
target_sources(fidseek_algorithms PRIVATE common/version.cpp)

# Each sub-area lists its own sources into fidseek_algorithms.
add_subdirectory(estimation)
add_subdirectory(search)
add_subdirectory(kinematics)
add_subdirectory(mission)
set_source_files_properties(common/version.cpp PROPERTIES COMPILE_DEFINITIONS FIDSEEK_VERSION="${PROJECT_VERSION}")
