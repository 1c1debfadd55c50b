# cov-run: in-process runs and studies (library transport, or the node classes over memq);
# cov-merge: a study's parts (cov-run --shard) folded into the study's outputs.
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The program version a part records (Shard.h): rewritten at every build when it changes.
set(COV_RUN_VERSION_H ${CMAKE_CURRENT_BINARY_DIR}/generated/Version.h)
add_custom_target(cov_run_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${COV_RUN_VERSION_H} -P ${CMAKE_CURRENT_SOURCE_DIR}/Version.cmake
  BYPRODUCTS ${COV_RUN_VERSION_H}
  COMMENT "cov-run's version (git describe)")

add_library(cov_run_study STATIC Experiment.cpp Progress.cpp Shard.cpp)
cov_target_settings(cov_run_study)
add_dependencies(cov_run_study cov_run_version)
target_include_directories(cov_run_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                         PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cov_run_study PUBLIC cov::report cov::team Threads::Threads
                                    PRIVATE nlohmann_json::nlohmann_json)

add_executable(cov-run main.cpp)
cov_target_settings(cov-run)
target_link_libraries(cov-run PRIVATE cov_run_study)

add_executable(cov-merge merge.cpp)
cov_target_settings(cov-merge)
target_link_libraries(cov-merge PRIVATE cov_run_study)
