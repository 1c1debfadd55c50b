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
