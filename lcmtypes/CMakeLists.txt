# The messages of the team (package cov), generated at build time into the build tree
# (docs/PLATFORM.md "CMake"): C++ headers always, Python modules and a Java jar as optional
# targets for log readers and lcm-spy. Generated code never goes into git.
include(${PROJECT_SOURCE_DIR}/cmake/CovLcmGen.cmake)
cov_find_lcm_gen()

file(GLOB COV_LCM_TYPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cov/*.lcm)
set(COV_LCM_CPP_DIR ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(COV_LCM_HEADERS)
foreach(lcm_file ${COV_LCM_TYPES})
  get_filename_component(stem ${lcm_file} NAME_WE)
  list(APPEND COV_LCM_HEADERS ${COV_LCM_CPP_DIR}/cov/${stem}.hpp)
endforeach()

add_custom_command(
  OUTPUT ${COV_LCM_HEADERS}
  COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-hpath ${COV_LCM_CPP_DIR} ${COV_LCM_TYPES}
  DEPENDS ${COV_LCM_TYPES}
  COMMENT "lcm-gen --cpp: cov/*.lcm"
  VERBATIM)
add_custom_target(cov_lcmtypes_cpp DEPENDS ${COV_LCM_HEADERS})

# Installed (the layout: cmake/CovInstall.cmake): the .lcm sources, and the C++ headers beside
# libcov's, in include/cov/ as the generated code includes them ("cov/tick_t.hpp").
install(FILES ${COV_LCM_TYPES} DESTINATION ${CMAKE_INSTALL_DATADIR}/cov/lcmtypes/cov
        COMPONENT runtime)
install(FILES ${COV_LCM_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cov COMPONENT dev)

# The headers as SYSTEM includes: the generated code is not held to the project's warnings.
add_library(cov_lcmtypes INTERFACE)
add_library(cov::lcmtypes ALIAS cov_lcmtypes)
set_target_properties(cov_lcmtypes PROPERTIES EXPORT_NAME lcmtypes)  # installed as cov::lcmtypes
add_dependencies(cov_lcmtypes cov_lcmtypes_cpp)
target_include_directories(cov_lcmtypes SYSTEM INTERFACE $<BUILD_INTERFACE:${COV_LCM_CPP_DIR}>
                                                          $<INSTALL_INTERFACE:include>)
target_link_libraries(cov_lcmtypes INTERFACE PkgConfig::LCM)

# Python modules (for log readers; needs the `lcm` module from PyPI to decode live traffic):
#   cmake --build build --target cov_lcmtypes_python   ->  build/lcmtypes/python/cov/*.py
set(COV_LCM_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
add_custom_target(cov_lcmtypes_python
  COMMAND ${LCM_GEN_EXECUTABLE} --python --ppath ${COV_LCM_PY_DIR} ${COV_LCM_TYPES}
  DEPENDS ${COV_LCM_TYPES}
  COMMENT "lcm-gen --python: cov/*.lcm -> ${COV_LCM_PY_DIR}"
  VERBATIM)

# Java classes in a jar (for lcm-spy): needs javac, jar and lcm.jar (Debian: liblcm-java).
#   cmake --build build --target cov_lcmtypes_java   ->  build/lcmtypes/cov_lcmtypes.jar
find_package(Java QUIET COMPONENTS Development)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java /usr/local/share/java)
if(Java_FOUND AND LCM_JAR)
  set(COV_LCM_JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(COV_LCM_JAR ${CMAKE_CURRENT_BINARY_DIR}/cov_lcmtypes.jar)
  add_custom_target(cov_lcmtypes_java
    COMMAND ${CMAKE_COMMAND} -E make_directory ${COV_LCM_JAVA_DIR}/classes
    COMMAND ${LCM_GEN_EXECUTABLE} --java --jpath ${COV_LCM_JAVA_DIR}/src ${COV_LCM_TYPES}
    COMMAND ${CMAKE_COMMAND} -DJAVAC=${Java_JAVAC_EXECUTABLE} -DJAR=${Java_JAR_EXECUTABLE}
            -DLCM_JAR=${LCM_JAR} -DSRC=${COV_LCM_JAVA_DIR}/src -DOUT=${COV_LCM_JAVA_DIR}/classes
            -DJARFILE=${COV_LCM_JAR} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildJar.cmake
    DEPENDS ${COV_LCM_TYPES}
    COMMENT "lcm-gen --java: cov/*.lcm -> ${COV_LCM_JAR}"
    VERBATIM)
else()
  message(STATUS "lcmtypes: no javac/jar or no lcm.jar (apt-get install liblcm-java): "
                 "target cov_lcmtypes_java is not available")
endif()
