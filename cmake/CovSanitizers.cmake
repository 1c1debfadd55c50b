# COV_SANITIZE: the sanitizers every target of the build is compiled and linked with, as
# -fsanitize takes them (`address`, `address,undefined`); empty (the default) for none.
# A finding stops the program (no recovery), so a test that triggers one fails.
set(COV_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

if(COV_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "COV_SANITIZE=${COV_SANITIZE} needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=${COV_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${COV_SANITIZE})
endif()
