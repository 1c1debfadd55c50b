# What `cmake --install build [--prefix DIR]` puts under the prefix, every path relative to it
# (GNUInstallDirs), so that an installed tree still works when it is moved, and in which
# component (the Debian package it goes to: cmake/CovPackage.cmake):
#   bin/                       the programs                                          runtime
#   bin/cov-view               the viewer (a window)                                 view
#   share/cov/scenarios/       the paper's scenarios                                 runtime
#   share/cov/lcmtypes/cov/    the messages' .lcm sources (lcmtypes/)                runtime
#   include/cov/               libcov's headers, and the messages' generated C++     dev
#   lib/libcov.a               libcov, exported as cov::cov (and the messages as     dev
#                              cov::lcmtypes)
#   lib/cmake/cov/             covConfig.cmake, its version file and the exported    dev
#                              target
# The systemd units, their environment file and the service user are the runtime package's
# only (cmake/CovPackage.cmake), not in a plain `cmake --install`.
# Included at the end of the top-level CMakeLists: it installs targets defined elsewhere.
include(CMakePackageConfigHelpers)

install(TARGETS cov-run cov-merge cov-launch cov-analyze cov-sim cov-agent cov-coordinator
                cov-base-adapter
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The viewer links OpenCV's highgui (a window: GTK, X11 and a hundred more libraries) that a
# robot computer does not need: its own package.
install(TARGETS cov-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT view)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cov/scenarios COMPONENT runtime)

set(COV_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cov)
install(TARGETS cov cov_lcmtypes EXPORT covTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libcov/include/cov
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(EXPORT covTargets NAMESPACE cov:: DESTINATION ${COV_CMAKE_INSTALL_DIR} COMPONENT dev)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/covConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/covConfig.cmake
                              INSTALL_DESTINATION ${COV_CMAKE_INSTALL_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/covConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/covConfig.cmake ${PROJECT_BINARY_DIR}/covConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/CovLibcovDependencies.cmake
        DESTINATION ${COV_CMAKE_INSTALL_DIR} COMPONENT dev)
