# libcov: the model and controllers of the paper. No messaging here (docs/ARCHITECTURE.md).
file(GLOB_RECURSE COV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE COV_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/cov/*.h)

add_library(cov ${COV_SOURCES} ${COV_HEADERS})
add_library(cov::cov ALIAS cov)
cov_target_settings(cov)
target_include_directories(cov
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The per-step loops run on vector lanes with an AVX2 variant chosen at run time
# (src/util/Lanes.h); -Wno-psabi: the four-lane helpers are always inlined into the AVX2
# functions, so GCC's note on their calling convention does not apply.
target_compile_options(cov PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>)
# The scenario's PNGs are read with libpng (src/util/ImageFile.h), not OpenCV's imgcodecs: it
# and the hundred libraries it needs made every program's start 60-170 ms longer.
target_link_libraries(cov
  PUBLIC Eigen3::Eigen mrpt::containers mrpt::config
  PRIVATE opencv_core opencv_imgproc PNG::PNG)
