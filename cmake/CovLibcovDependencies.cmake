# What libcov needs, in one place: found by the build (find_package) and, for a project that
# links the installed cov::cov, by covConfig.cmake (find_dependency). Eigen and MRPT's
# containers and config are in its public headers and link interface; OpenCV and libpng are
# linked by its static library.
#   cov_find_libcov_dependencies(find_package REQUIRED)   or   (find_dependency)
macro(cov_find_libcov_dependencies command)
  cmake_language(CALL ${command} Eigen3 3.3 ${ARGN} NO_MODULE)
  cmake_language(CALL ${command} mrpt-containers ${ARGN})
  cmake_language(CALL ${command} mrpt-config ${ARGN})
  cmake_language(CALL ${command} OpenCV ${ARGN} COMPONENTS core imgproc)
  cmake_language(CALL ${command} PNG ${ARGN})
endmacro()
