# sins_scenario: scenario files in TOML (docs/scenario-files.md), read with toml++ v3.
# Debian's libtomlplusplus-dev ships a CMake package (tomlplusplus::tomlplusplus, linking the shared
# libtomlplusplus) and a pkg-config file; the pkg-config file is the fallback for systems without
# the CMake package.
find_package(tomlplusplus 3 CONFIG QUIET)
if(TARGET tomlplusplus::tomlplusplus)
  set(SINS_TOMLPLUSPLUS_TARGET tomlplusplus::tomlplusplus)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SINS_TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus>=3)
  set(SINS_TOMLPLUSPLUS_TARGET PkgConfig::SINS_TOMLPLUSPLUS)
endif()

add_library(sins_scenario STATIC src/scenario.cpp)
target_include_directories(sins_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sins_scenario
  PUBLIC sins_sim_common
  PRIVATE sins_warnings ${SINS_TOMLPLUSPLUS_TARGET})
