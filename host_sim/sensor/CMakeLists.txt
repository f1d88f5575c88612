# sins_sensor: the IMU sensor model (axes, size effect, error sources, frame stream).
add_library(sins_sensor STATIC
  src/portable_random.cpp
  src/sensor_axes.cpp
  src/sensor_model.cpp)
target_include_directories(sins_sensor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sins_sensor PUBLIC sins_sim_common sins::kernel PRIVATE sins_warnings)
