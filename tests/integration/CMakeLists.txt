# Whole programs against each other: fidseek-sim serve's devices through the real drivers.
fidseek_add_test(NAME integration_tests SOURCES serve_test.cpp LIBS fidseek_pioneer)
target_compile_definitions(integration_tests PRIVATE FIDSEEK_SIM_PATH="$<TARGET_FILE:fidseek-sim>")
add_dependencies(integration_tests fidseek-sim)

fidseek_add_test(NAME mission_world_tests SOURCES zero_noise_mission_test.cpp run_truth_test.cpp
                 survey_test.cpp LIBS fidseek_experiment)
target_compile_definitions(mission_world_tests PRIVATE FIDSEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# An ARCOS host written in python3 from the manual (not our codec) finds serve --tcp on
# 127.0.0.1:8101 with no arguments: sync, CONFIG with the P3-DX's fields, SETV capping a VEL,
# sonar ranges changing as the world's base drives beside the short scenario's artifact.
# BATTERYINFO 1 answered with three batteries at the SIP voltage's lead-acid charge.
# Host only (python3); skipped (77) when port 8101 is taken on the machine. ~7 s.
add_test(NAME serve_tcp_arcos_host
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/arcos_tcp_host.py $<TARGET_FILE:fidseek-sim>
          ${PROJECT_SOURCE_DIR}/simulation/scenarios/short.toml)
set_tests_properties(serve_tcp_arcos_host PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# A Dynamixel protocol 2.0 master written in python3 from the ROBOTIS e-manual (not our codec)
# on serve --dynamixel-protocol 2's arm bus: broadcast PING and READ of the eight servos' models,
# SYNC_WRITE of torque and goals to two servos, REG_WRITE held until one ACTION starts both.
# Host only (python3). ~3 s.
add_test(NAME serve_dynamixel2_master
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/dynamixel2_master.py $<TARGET_FILE:fidseek-sim>)
set_tests_properties(serve_dynamixel2_master PROPERTIES TIMEOUT 60)
