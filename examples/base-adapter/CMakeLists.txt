# cov-base-adapter: one robot's commands (command_t) to wheel speeds of a differential-drive
# base, held at zero when the commands stop (docs/ROBOTS.md "The base adapter"). The library
# is what tests/examples/ tests; main.cpp is the program around it.
add_library(cov_base_adapter STATIC BaseAdapter.cpp)
add_library(cov::base_adapter ALIAS cov_base_adapter)
cov_target_settings(cov_base_adapter)
target_include_directories(cov_base_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_base_adapter PUBLIC cov::net)

add_executable(cov-base-adapter main.cpp)
cov_target_settings(cov-base-adapter)
target_link_libraries(cov-base-adapter PRIVATE cov::base_adapter)
