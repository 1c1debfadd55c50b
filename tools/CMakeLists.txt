# Command-line tools over libcov: libraries first, each on the ones below it only
# (programs -> analysis -> team -> report -> libcov; report and cov-launch -> process), then
# the programs.
add_subdirectory(process)
add_subdirectory(report)
add_subdirectory(team)
add_subdirectory(analysis)

add_subdirectory(run)
add_subdirectory(launch)
add_subdirectory(analyze)
add_subdirectory(view)
