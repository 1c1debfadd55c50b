# An outside project that uses the installed libcov (tests/install/InstallAndConsume.cmake).
cmake_minimum_required(VERSION 3.22)
project(cov_consumer LANGUAGES CXX)

find_package(cov 0.1 REQUIRED)
add_executable(cov_consumer main.cpp)
target_link_libraries(cov_consumer PRIVATE cov::cov cov::lcmtypes)
