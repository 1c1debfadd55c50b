# Debian packages for robot computers: `cpack -G DEB` in the build folder (README.md "Deploy on
# robots") makes three, from the components of cmake/CovInstall.cmake, under /usr:
#   cov       runtime: the programs, the scenarios, the messages' .lcm files, and what runs
#             them as services: cov-agent@.service (the instance is the agent id),
#             cov-coordinator.service, cov-sim.service, all reading the conffile
#             /etc/cov/cov.env, run as the user cov (sysusers.d, made by the postinst); its
#             dependencies are the libraries the programs link (dpkg-shlibdeps)
#   cov-dev   libcov.a, its headers and the messages' C++, the CMake config (find_package(cov))
#             and the Debian -dev packages that config finds
#   cov-view  cov-view, the map viewer, for a desktop: its window's libraries (OpenCV's highgui,
#             GTK) stay off the robots
# The version is the project's. tests/install/deb_package.sh builds, checks and installs them.
# Included after cmake/CovInstall.cmake.
set(COV_PACKAGE_MAINTAINER "persistent_coverage maintainers <cov@localhost>"
    CACHE STRING "The Maintainer field of the Debian packages")
set(COV_PACKAGING_DIR ${PROJECT_SOURCE_DIR}/packaging)

# The units, made from one template each and the blocks they share (one place for the
# hardening). Package only (EXCLUDE_FROM_ALL): a plain `cmake --install --prefix ~/.local`
# installs no service.
file(READ ${COV_PACKAGING_DIR}/systemd/unit-common.conf COV_UNIT_COMMON)
file(READ ${COV_PACKAGING_DIR}/systemd/service-common.conf COV_SERVICE_COMMON)
string(STRIP "${COV_UNIT_COMMON}" COV_UNIT_COMMON)
string(STRIP "${COV_SERVICE_COMMON}" COV_SERVICE_COMMON)
set(COV_UNITS)
foreach(unit cov-agent@.service cov-coordinator.service cov-sim.service)
  configure_file(${COV_PACKAGING_DIR}/systemd/${unit}.in ${PROJECT_BINARY_DIR}/packaging/${unit}
                 @ONLY)
  list(APPEND COV_UNITS ${PROJECT_BINARY_DIR}/packaging/${unit})
endforeach()
# Destinations relative to the packaging prefix /usr, but the conffile's: /etc is not under it.
install(FILES ${COV_UNITS} DESTINATION lib/systemd/system COMPONENT runtime EXCLUDE_FROM_ALL)
install(FILES ${COV_PACKAGING_DIR}/cov.sysusers DESTINATION lib/sysusers.d RENAME cov.conf
        COMPONENT runtime EXCLUDE_FROM_ALL)
install(FILES ${COV_PACKAGING_DIR}/cov.env DESTINATION /etc/cov
        PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ
        COMPONENT runtime EXCLUDE_FROM_ALL)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/ROBOTS.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/cov COMPONENT runtime EXCLUDE_FROM_ALL)

set(CPACK_PACKAGE_NAME cov)
set(CPACK_PACKAGE_VENDOR "persistent_coverage")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${COV_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# The conffile's absolute destination is staged under the package root, not written to /etc.
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)
set(CPACK_COMPONENTS_ALL runtime dev view)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME cov)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# cov-run's pictures (gnuplot), cov-launch --log (lcm-logger), cov-analyze's video (ffmpeg).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "gnuplot-nox, liblcm-bin")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "ffmpeg")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA
    ${COV_PACKAGING_DIR}/debian/conffiles ${COV_PACKAGING_DIR}/debian/postinst
    ${COV_PACKAGING_DIR}/debian/prerm ${COV_PACKAGING_DIR}/debian/postrm)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# The first line is the synopsis (CPackDeb wraps the rest).
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "persistent multi-robot coverage with a variable coverage action\nThe programs (cov-agent, cov-coordinator, cov-sim, cov-run, cov-merge,\ncov-launch, cov-analyze, cov-base-adapter), the scenarios and the messages, and the systemd\nunits of a robot computer (cov-agent@<id>, cov-coordinator, cov-sim)\nreading /etc/cov/cov.env.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME cov-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# What covConfig.cmake finds (cmake/CovLibcovDependencies.cmake; LCM through pkg-config).
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.3), libmrpt-containers-dev, libmrpt-config-dev, libopencv-dev, libpng-dev, liblcm-dev, pkg-config")
set(CPACK_DEBIAN_DEV_DESCRIPTION
    "persistent multi-robot coverage: libcov and the messages (development files)\nlibcov (the model and controllers, a static library), its headers and the\nmessages' C++ headers, with the CMake config: find_package(cov), cov::cov,\ncov::lcmtypes.")

set(CPACK_DEBIAN_VIEW_PACKAGE_NAME cov-view)
set(CPACK_DEBIAN_VIEW_PACKAGE_SECTION science)
set(CPACK_DEBIAN_VIEW_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_VIEW_PACKAGE_DEPENDS "cov (= ${PROJECT_VERSION}-1)")
set(CPACK_DEBIAN_VIEW_DESCRIPTION
    "persistent multi-robot coverage: the live map viewer\ncov-view shows a running mission (or a replayed log) over LCM: the team's\ncoverage map, the agents, their footprints and objectives, in a window or\nas PNG frames (a desktop's program, not a robot's).")

include(CPack)
