# What `cmake --install` puts on the robot besides the binary (README.md "Deploying to the
# robot"): the systemd unit, the udev rules, the sysusers.d entry for the fidseek user, and the
# configuration under etc/. Included from firmware/CMakeLists.txt after GNUInstallDirs.
#
# Every destination is relative to the prefix, so `DESTDIR=/tmp/stage cmake --install build` and
# `cmake --install build --prefix /tmp/stage` both give a staging tree to copy to the robot's
# prefix (/usr/local by default: systemd, udev and systemd-sysusers all read /usr/local/lib/...).
# The unit names absolute paths, taken from CMAKE_INSTALL_PREFIX at configure time: the prefix
# the tree is meant for on the robot, not the staging root.

set(FIDSEEK_BINDIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}")
set(FIDSEEK_DATADIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/fidseek")
set(FIDSEEK_SYSCONFDIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_SYSCONFDIR}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/fidseek.service.in ${PROJECT_BINARY_DIR}/deploy/fidseek.service @ONLY)

# Not ${CMAKE_INSTALL_LIBDIR}: these directories are lib/ on every architecture (lib64 and the
# multiarch lib/<triplet> are for libraries only).
install(FILES ${PROJECT_BINARY_DIR}/deploy/fidseek.service DESTINATION lib/systemd/system)
install(FILES ${CMAKE_CURRENT_LIST_DIR}/99-fidseek.rules DESTINATION lib/udev/rules.d)
install(FILES ${CMAKE_CURRENT_LIST_DIR}/fidseek.sysusers DESTINATION lib/sysusers.d RENAME fidseek.conf)

# etc/fidseek/fidseek.toml: the sample configuration, installed only where none is yet, so a
# reinstall or an upgrade keeps the operator's edited copy (the pristine sample is always
# refreshed in share/fidseek/). file(INSTALL) adds DESTDIR itself; the EXISTS test must too.
set(fidseek_sample_config ${PROJECT_SOURCE_DIR}/firmware/fidseek.example.toml)
install(CODE "
  set(fidseek_config_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_SYSCONFDIR}/fidseek\")
  if(EXISTS \"\$ENV{DESTDIR}\${fidseek_config_dir}/fidseek.toml\")
    message(STATUS \"Keeping: \$ENV{DESTDIR}\${fidseek_config_dir}/fidseek.toml (the operator's copy)\")
  else()
    file(INSTALL DESTINATION \"\${fidseek_config_dir}\" TYPE FILE
         PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ
         RENAME fidseek.toml FILES \"${fidseek_sample_config}\")
  endif()
")
