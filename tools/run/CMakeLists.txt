# cov-run: in-process runs and studies (library transport, or the node classes over memq).
find_package(Threads REQUIRED)
add_executable(cov-run main.cpp Experiment.cpp Progress.cpp)
cov_target_settings(cov-run)
target_link_libraries(cov-run PRIVATE cov::report cov::team Threads::Threads)
