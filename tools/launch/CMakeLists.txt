# cov-launch: a whole mission as processes (cov-sim, cov-coordinator, the agents, lcm-logger);
# cov::analysis for LogReader (the log it leaves is checked), cov::team through it.
add_executable(cov-launch main.cpp Launcher.cpp ChildProcess.cpp)
cov_target_settings(cov-launch)
target_link_libraries(cov-launch PRIVATE cov::analysis cov::process)
