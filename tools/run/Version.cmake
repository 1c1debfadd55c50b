# Writes Version.h (COV_RUN_VERSION: "<project version> (<git describe --always --dirty>)"),
# touching it only when the text changes. Run at every build by tools/run/CMakeLists.txt:
#   cmake -DSOURCE_DIR=... -DVERSION=... -DOUT=.../Version.h -P Version.cmake
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR describe STREQUAL "")
  set(describe "not a git checkout")
endif()
file(WRITE "${OUT}.new" "#pragma once\n#define COV_RUN_VERSION \"${VERSION} (${describe})\"\n")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
