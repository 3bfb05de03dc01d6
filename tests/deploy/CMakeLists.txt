# Deployment (README.md "Deploying to the robot"): `cmake --install` of this build into a scratch
# DESTDIR lays out the files the README lists, the installed fidseek runs (under qemu-user in a
# cross build) and accepts the installed configuration. Needs the whole build (cmake --install
# installs every target with an install rule), as `cmake --build` followed by ctest gives.
set(deploy_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(deploy_check ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ARGS ${PROJECT_BINARY_DIR} ${deploy_stage}
  ${CMAKE_INSTALL_PREFIX} ${PROJECT_SOURCE_DIR}/README.md ${FIDSEEK_BUILD_SIMULATOR} ${PROJECT_VERSION}
  ${CMAKE_CROSSCOMPILING_EMULATOR})

function(fidseek_add_deploy_check step)
  cmake_parse_arguments(ARG "" "" "FIXTURE;REQUIRES" ${ARGN})
  set(args ${deploy_check})
  list(TRANSFORM args REPLACE "^ARGS$" ${step})
  add_test(NAME "deploy: ${step}" COMMAND bash ${args})
  set_tests_properties("deploy: ${step}" PROPERTIES TIMEOUT 120 RESOURCE_LOCK fidseek_deploy_stage)
  if(ARG_FIXTURE)
    set_tests_properties("deploy: ${step}" PROPERTIES FIXTURES_SETUP ${ARG_FIXTURE})
  endif()
  if(ARG_REQUIRES)
    set_tests_properties("deploy: ${step}" PROPERTIES FIXTURES_REQUIRED ${ARG_REQUIRES})
  endif()
endfunction()

fidseek_add_deploy_check(install FIXTURE fidseek_deploy_tree)
foreach(step layout version check-config unit)
  fidseek_add_deploy_check(${step} REQUIRES fidseek_deploy_tree)
endforeach()
# systemd's own checks of the unit and the sysusers.d entry, where its tools are installed
# (Debian's systemd package; udev rules have no offline checker before udevadm verify, 254).
find_program(FIDSEEK_SYSTEMD_ANALYZE systemd-analyze)
find_program(FIDSEEK_SYSTEMD_SYSUSERS systemd-sysusers)
if(FIDSEEK_SYSTEMD_ANALYZE)
  fidseek_add_deploy_check(systemd-verify REQUIRES fidseek_deploy_tree)
endif()
if(FIDSEEK_SYSTEMD_SYSUSERS)
  fidseek_add_deploy_check(sysusers REQUIRES fidseek_deploy_tree)
endif()
# These two install again (into the same stage, hence the lock and no fixture dependency).
fidseek_add_deploy_check(keep-config)
fidseek_add_deploy_check(prefix-staging)
