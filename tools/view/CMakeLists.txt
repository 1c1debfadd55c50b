# cov-view: the live view of a mission (OpenCV drawing; a window when highgui and a display
# exist, PNG frames with --headless), and cov-spy: lcm-spy with the team's types.

add_library(cov_view_render STATIC MapRenderer.cpp)
cov_target_settings(cov_view_render)
target_include_directories(cov_view_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_view_render PUBLIC cov::analysis opencv_core opencv_imgproc)

add_executable(cov-view main.cpp)
cov_target_settings(cov-view)
target_link_libraries(cov-view PRIVATE cov_view_render opencv_imgcodecs)
find_package(OpenCV QUIET COMPONENTS highgui)
if(OpenCV_FOUND AND TARGET opencv_highgui)
  target_link_libraries(cov-view PRIVATE opencv_highgui)
  target_compile_definitions(cov-view PRIVATE COV_VIEW_HAVE_HIGHGUI=1)
  message(STATUS "cov-view: OpenCV highgui found: a window when a display exists")
else()
  message(STATUS "cov-view: no OpenCV highgui: --headless only")
endif()

# lcm-spy (docs/PLATFORM.md "LCM": Debian's script needs liblcm-java and passes -Xincgc, which
# Java 17 refuses): `cmake --build build --target cov-spy` builds the types jar
# (lcmtypes' cov_lcmtypes_java) and bin/cov-spy, which runs java -cp lcm.jar:<jar> lcm.spy.Spy.
if(TARGET cov_lcmtypes_java)
  find_package(Java QUIET COMPONENTS Runtime)
  set(COV_SPY_JAVA ${Java_JAVA_EXECUTABLE})
  set(COV_SPY_LCM_JAR ${LCM_JAR})
  set(COV_SPY_TYPES_JAR ${PROJECT_BINARY_DIR}/lcmtypes/cov_lcmtypes.jar)
  configure_file(cov-spy.sh.in ${PROJECT_BINARY_DIR}/cov-spy.sh @ONLY)
  add_custom_target(cov-spy
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_BINARY_DIR}/cov-spy.sh
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/cov-spy
    COMMAND chmod +x ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/cov-spy
    DEPENDS cov_lcmtypes_java ${PROJECT_BINARY_DIR}/cov-spy.sh
    COMMENT "cov-spy: lcm-spy with ${COV_SPY_TYPES_JAR}"
    VERBATIM)
else()
  message(STATUS "cov-spy: not available (needs javac, jar and lcm.jar: apt-get install "
                 "default-jdk-headless liblcm-java)")
endif()
