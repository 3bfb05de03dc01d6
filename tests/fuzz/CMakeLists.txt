# Fuzz targets (README.md in this folder). Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput
# with its invariants. With FIDSEEK_FUZZ (the `fuzz` preset: clang, libFuzzer, ASan + UBSan)
# each becomes a libFuzzer program fuzz_<name>; in every other build it is linked with
# replay_main.cpp into fuzz_replay_<name>, and the ctest of that name feeds it the committed
# corpus and regression inputs, so they are replayed on every run (cross builds: under qemu).
#
# fidseek_add_fuzz_target(NAME name LIBS ... INPUTS folder...)
function(fidseek_add_fuzz_target)
  cmake_parse_arguments(ARG "" "NAME" "LIBS;INPUTS" ${ARGN})
  if(FIDSEEK_FUZZ)
    add_executable(fuzz_${ARG_NAME} ${ARG_NAME}_fuzz.cpp)
    target_link_options(fuzz_${ARG_NAME} PRIVATE -fsanitize=fuzzer)
    set(target fuzz_${ARG_NAME})
  else()
    add_executable(fuzz_replay_${ARG_NAME} ${ARG_NAME}_fuzz.cpp replay_main.cpp)
    set(target fuzz_replay_${ARG_NAME})
    if(CMAKE_CROSSCOMPILING)
      target_link_options(${target} PRIVATE -static)
    endif()
    add_test(NAME fuzz_replay_${ARG_NAME} COMMAND ${target} ${ARG_INPUTS})
    set_tests_properties(fuzz_replay_${ARG_NAME} PROPERTIES TIMEOUT 120)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} fidseek::warnings)
endfunction()

set(here ${CMAKE_CURRENT_SOURCE_DIR})
fidseek_add_fuzz_target(NAME arcos_decoder LIBS fidseek_pioneer_codec
  INPUTS ${here}/corpus/arcos_decoder)
fidseek_add_fuzz_target(NAME standard_sip LIBS fidseek_pioneer_codec
  INPUTS ${here}/corpus/standard_sip)
fidseek_add_fuzz_target(NAME protocol1_decoder LIBS fidseek_cyton_codec
  INPUTS ${here}/corpus/protocol1_decoder)
fidseek_add_fuzz_target(NAME protocol2_decoder LIBS fidseek_cyton_codec
  INPUTS ${here}/corpus/protocol2_decoder ${here}/regressions/protocol2_decoder)
fidseek_add_fuzz_target(NAME firmware_config LIBS fidseek_firmware_config fidseek::toml_input
  INPUTS ${here}/corpus/firmware_config ${here}/regressions/toml)
fidseek_add_fuzz_target(NAME toml_boundary LIBS fidseek::toml_input fidseek::toml
  INPUTS ${here}/corpus/toml_boundary ${here}/regressions/toml)
fidseek_add_fuzz_target(NAME run_log_reader LIBS fidseek_firmware_core
  INPUTS ${here}/corpus/run_log_reader ${here}/regressions/run_log_reader)
if(FIDSEEK_BUILD_SIMULATOR)
  fidseek_add_fuzz_target(NAME scenario LIBS fidseek_world fidseek::toml_input
    INPUTS ${here}/corpus/scenario ${here}/regressions/toml)
endif()
