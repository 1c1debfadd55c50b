# install.consumer: `cmake --install` into a temporary prefix, the prefix moved elsewhere (an
# installed tree must not depend on where it was installed), then an outside project
# (consumer/) configured, built and run against it with find_package(cov) and cov::cov.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallAndConsume.cmake)
# Alone: its compile of the consumer would take the CPU from the wall-clock tests beside it.
set_tests_properties(install.consumer PROPERTIES TIMEOUT 300 LABELS install RUN_SERIAL TRUE)

# install.deb_package: the Debian packages of cmake/CovPackage.cmake built with cpack, their
# contents, dependencies, units and conffile checked, unpacked into a scratch root where the
# installed cov-run runs and the consumer builds against cov-dev (tests/README.md).
add_test(NAME install.deb_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_VERSION} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/deb ${CMAKE_CXX_COMPILER}
                 "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install.deb_package PROPERTIES TIMEOUT 300 LABELS install RUN_SERIAL TRUE)
