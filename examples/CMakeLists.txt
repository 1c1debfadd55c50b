# Programs that show how to put the team on real hardware (docs/ROBOTS.md); built and tested
# like the rest, not installed.
add_subdirectory(base-adapter)
