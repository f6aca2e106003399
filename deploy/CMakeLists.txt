# Installation and the Debian package (docs/operations.md "Installing"): fsdynd and fsdyn (their own
# install() rules, server/ and client/), and here the systemd unit, the server's config file and the bash
# completion of fsdyn.
#   make install [PREFIX=/usr/local] [DESTDIR=...]   (cmake --install)
#   make package                                     (cpack -G DEB: build/release/fsdyn_<version>_<arch>.deb)
include(GNUInstallDirs)

install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/completions/fsdyn.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME fsdyn)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/fsdynd.conf DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/fsdyn RENAME fsdynd.conf.example)

# The unit and the config name the install prefix's paths, which are known only at install time (`cmake
# --install --prefix P` may differ from the configured one): written then, from deploy/fsdynd.service. The
# prefix /usr keeps its configuration in /etc (the FHS; GNUInstallDirs does the same), any other in PREFIX/etc.
# An existing config file is left as it is: it is the administrator's.
# install(CODE) sees no variables of this file: the source folder is passed in first.
install(CODE "set(FSDYN_DEPLOY_DIR \"${CMAKE_CURRENT_SOURCE_DIR}\")")
install(CODE [[
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(fsdyn_etc "/etc")
  else()
    set(fsdyn_etc "${CMAKE_INSTALL_PREFIX}/etc")
  endif()
  file(READ "${FSDYN_DEPLOY_DIR}/fsdynd.service" unit)
  string(REPLACE "/usr/local/bin/fsdynd" "${CMAKE_INSTALL_PREFIX}/bin/fsdynd" unit "${unit}")
  string(REPLACE "/etc/fsdyn/fsdynd.conf" "${fsdyn_etc}/fsdyn/fsdynd.conf" unit "${unit}")
  string(REPLACE "Install the binary to /usr/local/bin, the config to /etc/fsdyn/fsdynd.conf, then:"
                 "Installed by `make install` or the fsdyn Debian package; then:" unit "${unit}")
  set(unit_dir "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/lib/systemd/system")
  file(MAKE_DIRECTORY "${unit_dir}")
  file(WRITE "${unit_dir}/fsdynd.service" "${unit}")
  message(STATUS "Installing: ${unit_dir}/fsdynd.service")
  set(conf "$ENV{DESTDIR}${fsdyn_etc}/fsdyn/fsdynd.conf")
  if(NOT EXISTS "${conf}")
    file(MAKE_DIRECTORY "$ENV{DESTDIR}${fsdyn_etc}/fsdyn")
    file(COPY_FILE "${FSDYN_DEPLOY_DIR}/fsdynd.conf" "${conf}")
    message(STATUS "Installing: ${conf}")
  endif()
]])

# Debian package of the installed files (cpack -G DEB). The runtime libraries come from Debian, found by
# dpkg-shlibdeps from the binaries.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "fsdyn")
set(CPACK_PACKAGE_VENDOR "fsdyn")
set(CPACK_PACKAGE_CONTACT "fsdyn maintainers <fsdyn@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "fluid-structure dynamics simulation service: fsdynd server and fsdyn CLI")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_SET_DESTDIR ON)  # install(CODE) above writes under DESTDIR with the real prefix (/usr, /etc)
set(CPACK_INSTALL_PREFIX "/usr")  # the prefix CPack installs with when it uses DESTDIR
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
