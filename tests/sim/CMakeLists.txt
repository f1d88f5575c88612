add_subdirectory(trajectory)
add_subdirectory(sensor)
add_subdirectory(reference)
add_subdirectory(scenario)
