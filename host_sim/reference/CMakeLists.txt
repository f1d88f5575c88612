# Independent reference strapdown mechanization (ECEF, quaternion, Magnus + RK4), used by the tests
# to cross-check the kernel. It shares no code with kernel/include/sins.
add_library(sins_reference STATIC src/reference_mechanization.cpp)
target_include_directories(sins_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sins_reference PUBLIC sins_sim_common PRIVATE sins_warnings)
target_compile_options(sins_reference PRIVATE -ffp-contract=off)
