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
  # UBSan's vptr check is left out: with it, GCC 12's code for LCM 1.3.1's untyped
  # subscriptions (lcm-cpp-impl.hpp, LCMMHUntypedSubscription::cb_func) is reported on every
  # message and, when let go on, calls the handler on a null object; a program of a dozen
  # lines with LCM alone does the same, and runs clean without the check.
  if(COV_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize=vptr)
    add_link_options(-fno-sanitize=vptr)
  endif()
endif()

# COV_FUZZ: the libFuzzer targets of the fuzz drivers (tests/fuzz/, cov_fuzz_<type>;
# tests/README.md "Fuzzing"). Needs clang with libFuzzer (Debian: clang-14, libfuzzer-14-dev,
# libclang-rt-14-dev; CXX=clang++-14). Every target gets libFuzzer's coverage instrumentation
# and AddressSanitizer.
option(COV_FUZZ "Build the libFuzzer targets of the fuzz drivers (clang)" OFF)
if(COV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COV_FUZZ=ON needs clang with libFuzzer, not ${CMAKE_CXX_COMPILER_ID} "
                        "(apt-get install clang-14 libfuzzer-14-dev libclang-rt-14-dev; "
                        "CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()
