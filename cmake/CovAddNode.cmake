# cov_add_node(NAME SOURCES file...): one LCM process of the team. Its node class becomes the
# library cov_NAME_node (alias cov::NAME_node), so that the in-process memq run links the same
# code, and main.cpp beside it the executable cov-NAME.
function(cov_add_node name)
  cmake_parse_arguments(PARSE_ARGV 1 NODE "" "" "SOURCES")
  if(NOT NODE_SOURCES)
    message(FATAL_ERROR "cov_add_node(${name}): no SOURCES")
  endif()
  set(lib cov_${name}_node)
  add_library(${lib} STATIC ${NODE_SOURCES})
  add_library(cov::${name}_node ALIAS ${lib})
  cov_target_settings(${lib})
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${lib} PUBLIC cov::net)

  add_executable(cov-${name} main.cpp)
  cov_target_settings(cov-${name})
  target_link_libraries(cov-${name} PRIVATE cov::${name}_node)
endfunction()
