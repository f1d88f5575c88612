# sins_trajectory: analytic carrier trajectories on the WGS-84 Earth and their exact IMU signals
# (the inverse navigation problem). docs/trajectory.md describes the model.
add_library(sins_trajectory STATIC
  src/gauss_legendre.cpp
  src/trajectory.cpp)
target_include_directories(sins_trajectory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# sins::kernel (PRIVATE) supplies the kernel's WGS-84 constants and -ffp-contract=off.
target_link_libraries(sins_trajectory PUBLIC sins_sim_common PRIVATE sins::kernel sins_warnings)
