# lcm-gen from the LCM that is linked, never just the first one on PATH (docs/PLATFORM.md
# "LCM"): the `lcm` package from PyPI installs an lcm-gen of its own version, whose C++ does
# not compile against another LCM's library. Needs pkg_check_modules(LCM ... lcm) first.
# The errors start with a space: CMake then prints them on one line, unwrapped.
function(cov_find_lcm_gen)
  find_program(LCM_GEN_EXECUTABLE lcm-gen PATHS ${LCM_PREFIX}/bin NO_DEFAULT_PATH
               DOC "lcm-gen of the linked LCM")
  if(NOT LCM_GEN_EXECUTABLE)
    message(FATAL_ERROR " lcm-gen not found in ${LCM_PREFIX}/bin, beside the linked LCM "
                        "${LCM_VERSION}: install it (Debian: apt-get install liblcm-bin) or pass "
                        "-DLCM_GEN_EXECUTABLE=<the lcm-gen of LCM ${LCM_VERSION}>")
  endif()
  execute_process(COMMAND ${LCM_GEN_EXECUTABLE} --version OUTPUT_VARIABLE out ERROR_VARIABLE out
                  RESULT_VARIABLE rc)
  string(REGEX MATCH "[0-9]+\\.[0-9]+(\\.[0-9]+)?" gen_version "${out}")
  if(NOT rc EQUAL 0 OR NOT gen_version VERSION_EQUAL LCM_VERSION)
    message(FATAL_ERROR " ${LCM_GEN_EXECUTABLE} is lcm-gen '${gen_version}' but the linked LCM "
                        "is ${LCM_VERSION}: pass -DLCM_GEN_EXECUTABLE=<the lcm-gen of LCM "
                        "${LCM_VERSION}> (Debian: /usr/bin/lcm-gen from liblcm-bin)")
  endif()
  message(STATUS "lcm-gen ${gen_version}: ${LCM_GEN_EXECUTABLE}")
endfunction()
