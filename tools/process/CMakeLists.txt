# cov::process: starting a program (fork/exec, async-signal-safe in the child), shared by the
# gnuplot runner of cov::report and cov-launch's children.
add_library(cov_process STATIC src/Spawn.cpp)
add_library(cov::process ALIAS cov_process)
cov_target_settings(cov_process)
target_include_directories(cov_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
