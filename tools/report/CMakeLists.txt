# cov::report: the reports every tool writes (summary.json, CSVs, gnuplot pictures), one
# implementation shared by cov-run, cov-launch and cov-analyze.
find_package(nlohmann_json 3 REQUIRED)
add_library(cov_report STATIC src/Summary.cpp src/OutputFiles.cpp src/Gnuplot.cpp src/PlotInputs.cpp src/TextFile.cpp
                              src/CoverageMapPlot.cpp src/Fig2Plot.cpp src/Fig3Plot.cpp
                              src/Fig5Plot.cpp)
add_library(cov::report ALIAS cov_report)
cov_target_settings(cov_report)
target_include_directories(cov_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cov_report PUBLIC cov::cov PRIVATE cov::process nlohmann_json::nlohmann_json)
