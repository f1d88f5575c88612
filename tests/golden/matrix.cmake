# One more host build of the golden runner, with another compiler or optimisation level, and its
# golden tests: configures the project into BUILD_DIR with only the runner, builds it and runs
# ctest -L golden there. The expected values are the same committed goldens as everywhere.
#
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DCXX=g++ -DFLAGS=-O0 -P matrix.cmake
cmake_minimum_required(VERSION 3.25)

execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=${FLAGS}
    -DSINS_BUILD_TESTS=OFF -DSINS_BUILD_HOST=OFF -DSINS_BUILD_BENCH=OFF -DSINS_BUILD_GOLDEN=ON
    -DSINS_GOLDEN_HOST_MATRIX=OFF
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden build ${CXX} ${FLAGS}: configuring ${BUILD_DIR} failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target sins_golden_runner
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden build ${CXX} ${FLAGS}: building the runner failed")
endif()
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${BUILD_DIR} -L golden
                        --output-on-failure RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden build ${CXX} ${FLAGS}: golden tests failed (see above)")
endif()
