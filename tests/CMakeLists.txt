find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# sins_add_gtest(NAME SOURCES src... [LIBS lib...])
# One executable per test area; gtest_discover_tests() registers each TEST as its own ctest so that
# `ctest -j` spreads long accuracy sweeps over the cores.
function(sins_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE sins::kernel sins_warnings GTest::gtest_main ${arg_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# One translation unit that includes every kernel header, for the freestanding and lint checks.
file(GLOB_RECURSE sins_kernel_headers CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/kernel/include/sins/*.hpp)
set(SINS_ALL_KERNEL_HEADERS_TU ${CMAKE_CURRENT_BINARY_DIR}/all_kernel_headers.cpp)
set(content "// Generated: includes every kernel header.\n")
foreach(h IN LISTS sins_kernel_headers)
  string(APPEND content "#include \"${h}\"\n")
endforeach()
file(CONFIGURE OUTPUT ${SINS_ALL_KERNEL_HEADERS_TU} CONTENT "${content}")

add_subdirectory(kernel)
add_subdirectory(lint)
add_subdirectory(freestanding)
add_subdirectory(consumer)
add_subdirectory(platform)
if(SINS_BUILD_HOST)
  add_subdirectory(sim)
  add_subdirectory(rt)
endif()
add_subdirectory(fuzz)
