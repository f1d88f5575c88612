# Golden-output regression tests (docs/determinism.md): committed IMU frame streams through the
# kernel, for every scenario x preset x scheme, on the host and on every cross target. A case
# passes when the runner's golden text equals the committed PRESET-SCHEME.golden line for line.
set(SINS_GOLDEN_SCENARIOS stationary_lab sar_flight coning polar_crossing)
set(SINS_GOLDEN_PRESETS f32 f64 q64)
set(SINS_GOLDEN_SCHEMES seed compensated compensated-rates)
set(SINS_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The runner's I/O: POSIX on hosted systems, semihosting on bare metal (the toolchain file sets
# SINS_BARE_METAL; sins::platform_mps2 brings the start-up code and the memory layout).
if(SINS_BARE_METAL)
  add_executable(sins_golden_runner runner/main.cpp runner/io_semihost.cpp)
  target_link_libraries(sins_golden_runner PRIVATE sins::platform_mps2)
else()
  add_executable(sins_golden_runner runner/main.cpp runner/io_hosted.cpp)
endif()
target_link_libraries(sins_golden_runner PRIVATE sins::kernel sins_warnings)

# The emulator (a list) travels to the comparison script as one '|'-separated argument.
string(REPLACE ";" "|" sins_golden_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
foreach(scenario IN LISTS SINS_GOLDEN_SCENARIOS)
  foreach(preset IN LISTS SINS_GOLDEN_PRESETS)
    foreach(scheme IN LISTS SINS_GOLDEN_SCHEMES)
      add_test(NAME golden.${scenario}.${preset}.${scheme}
        COMMAND ${CMAKE_COMMAND}
          -DRUNNER=$<TARGET_FILE:sins_golden_runner>
          -DEMULATOR=${sins_golden_emulator}
          -DSCENARIO_DIR=${SINS_GOLDEN_DIR}/${scenario}
          -DPRESET=${preset} -DSCHEME=${scheme}
          -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/actual/${scenario}/${preset}-${scheme}.golden
          -P ${SINS_GOLDEN_DIR}/compare.cmake)
      set_tests_properties(golden.${scenario}.${preset}.${scheme} PROPERTIES
        LABELS golden TIMEOUT 600)
    endforeach()
  endforeach()
endforeach()

if(SINS_BARE_METAL)
  # The bare-metal runner pulls in no heap, no exception or RTTI support and no libm.
  add_test(NAME golden.runner_is_pure
    COMMAND ${CMAKE_COMMAND} -DNM=${SINS_BARE_METAL_NM} -DELF=$<TARGET_FILE:sins_golden_runner>
            -P ${SINS_GOLDEN_DIR}/purity.cmake)
endif()

# The host builds besides this one: the same expected values from gcc at -O0 and -Os and from
# clang at -O2 (this build is the gcc -O2 one).
include(CMakeDependentOption)
cmake_dependent_option(SINS_GOLDEN_HOST_MATRIX
  "Also build and run the goldens with gcc -O0, gcc -Os and clang -O2" ON
  "NOT CMAKE_CROSSCOMPILING;NOT SINS_SANITIZE" OFF)
if(SINS_GOLDEN_HOST_MATRIX)
  foreach(build "g++|-O0" "g++|-Os" "clang++|-O2")
    string(REPLACE "|" ";" build "${build}")
    list(GET build 0 cxx)
    list(GET build 1 flags)
    string(REPLACE "+" "x" tag "${cxx}${flags}")
    add_test(NAME golden_build.${tag}
      COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/matrix/${tag}
        -DCXX=${cxx} -DFLAGS=${flags}
        -P ${SINS_GOLDEN_DIR}/matrix.cmake)
    set_tests_properties(golden_build.${tag} PROPERTIES LABELS golden TIMEOUT 900)
  endforeach()
endif()

if(NOT CMAKE_CROSSCOMPILING)
  # cmake --build --preset test --target golden-update: rewrites every PRESET-SCHEME.golden from
  # the committed inputs and prints what changed. Never run by CI.
  string(REPLACE ";" "|" sins_golden_scenarios "${SINS_GOLDEN_SCENARIOS}")
  string(REPLACE ";" "|" sins_golden_presets "${SINS_GOLDEN_PRESETS}")
  string(REPLACE ";" "|" sins_golden_schemes "${SINS_GOLDEN_SCHEMES}")
  add_custom_target(golden-update
    COMMAND ${CMAKE_COMMAND}
      -DRUNNER=$<TARGET_FILE:sins_golden_runner>
      -DGOLDEN_DIR=${SINS_GOLDEN_DIR}
      -DSCENARIOS=${sins_golden_scenarios} -DPRESETS=${sins_golden_presets}
      -DSCHEMES=${sins_golden_schemes}
      -P ${SINS_GOLDEN_DIR}/update.cmake
    COMMAND ${CMAKE_COMMAND}
      -DGOLDEN_DIR=${SINS_GOLDEN_DIR} -DDOC=${PROJECT_SOURCE_DIR}/docs/determinism.md
      -DSCENARIOS=${sins_golden_scenarios} -DPRESETS=${sins_golden_presets}
      -DSCHEMES=${sins_golden_schemes} -DMODE=write
      -P ${SINS_GOLDEN_DIR}/hash_table.cmake
    DEPENDS sins_golden_runner
    COMMENT "Rewriting the golden outputs in tests/golden"
    VERBATIM)
  add_test(NAME golden.hash_table_is_current
    COMMAND ${CMAKE_COMMAND}
      -DGOLDEN_DIR=${SINS_GOLDEN_DIR} -DDOC=${PROJECT_SOURCE_DIR}/docs/determinism.md
      -DSCENARIOS=${sins_golden_scenarios} -DPRESETS=${sins_golden_presets}
      -DSCHEMES=${sins_golden_schemes} -DMODE=check
      -P ${SINS_GOLDEN_DIR}/hash_table.cmake)
  set_tests_properties(golden.hash_table_is_current PROPERTIES LABELS golden)
  if(TARGET sins)
    # cmake --build --preset test --target golden-frames: regenerates the committed inputs
    # (frame streams and start states) from each SCENARIO/scenario.toml with `sins simulate`.
    # They depend on the host's libm and change only through this target; run golden-update
    # afterwards.
    add_custom_target(golden-frames
      COMMAND ${CMAKE_COMMAND}
        -DSINS=$<TARGET_FILE:sins>
        -DGOLDEN_DIR=${SINS_GOLDEN_DIR}
        -DSCENARIOS=${sins_golden_scenarios}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/frames
        -P ${SINS_GOLDEN_DIR}/frames.cmake
      DEPENDS sins
      COMMENT "Regenerating the golden inputs in tests/golden"
      VERBATIM)
  endif()
endif()
