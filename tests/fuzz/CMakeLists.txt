# Fuzzing of the IMU frame parser, the frame codec and the binary32 conversion (README.md here).
#
# With the tests (SINS_BUILD_TESTS, any compiler):
#   fuzz_imu_stream_replay   the fuzz function with a plain main that runs saved inputs;
#                            ctest fuzz_imu_stream_corpus runs it on every file of corpus/
#   fuzz_imu_make_corpus     writes the seed corpus; ctest fuzz_imu_stream_corpus_current checks
#                            that corpus/ holds what it writes
# With SINS_BUILD_FUZZ (clang; the `fuzz` preset):
#   fuzz_imu_stream          the libFuzzer program, with AddressSanitizer and
#                            UndefinedBehaviorSanitizer; ctest fuzz_imu_stream_60s fuzzes it for
#                            SINS_FUZZ_SECONDS, starting from corpus/. New inputs and crash files
#                            go to fuzz-run/ in this build directory; corpus/ is only read.

set(SINS_FUZZ_SEED_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

if(SINS_BUILD_TESTS)
  add_executable(fuzz_imu_stream_replay fuzz_imu_stream.cpp replay_main.cpp)
  target_link_libraries(fuzz_imu_stream_replay PRIVATE sins::kernel sins_warnings)
  add_test(NAME fuzz_imu_stream_corpus
    COMMAND fuzz_imu_stream_replay ${SINS_FUZZ_SEED_CORPUS})
  set_tests_properties(fuzz_imu_stream_corpus PROPERTIES TIMEOUT 300)

  add_executable(fuzz_imu_make_corpus make_corpus.cpp)
  target_link_libraries(fuzz_imu_make_corpus PRIVATE sins::kernel sins_warnings)
  add_test(NAME fuzz_imu_stream_corpus_current
    COMMAND ${CMAKE_COMMAND}
      -DGENERATOR=$<TARGET_FILE:fuzz_imu_make_corpus>
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/generated-corpus
      -DCORPUS_DIR=${SINS_FUZZ_SEED_CORPUS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.cmake)
endif()

if(SINS_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
      "SINS_BUILD_FUZZ needs clang for libFuzzer (the C++ compiler is ${CMAKE_CXX_COMPILER_ID}): "
      "configure with -DCMAKE_CXX_COMPILER=clang++, or use the fuzz preset")
  endif()
  set(SINS_FUZZ_SECONDS 60 CACHE STRING "How long ctest fuzz_imu_stream_60s fuzzes, in seconds")

  set(sins_fuzz_flags
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_executable(fuzz_imu_stream fuzz_imu_stream.cpp)
  target_link_libraries(fuzz_imu_stream PRIVATE sins::kernel sins_warnings)
  target_compile_options(fuzz_imu_stream PRIVATE ${sins_fuzz_flags})
  target_link_options(fuzz_imu_stream PRIVATE ${sins_fuzz_flags})

  # libFuzzer adds the inputs it finds to the first corpus directory and writes crash, leak and
  # timeout inputs under -artifact_prefix: both in the build tree. The seed corpus is only read.
  set(run_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz-run)
  add_test(NAME fuzz_imu_stream_run_dirs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${run_dir}/corpus ${run_dir}/artifacts)
  set_tests_properties(fuzz_imu_stream_run_dirs PROPERTIES FIXTURES_SETUP fuzz_imu_stream_dirs)
  # Any crash, sanitizer report, leak or timeout ends the run with a non-zero exit.
  add_test(NAME fuzz_imu_stream_60s
    COMMAND fuzz_imu_stream
      -max_total_time=${SINS_FUZZ_SECONDS}
      -timeout=20
      -print_final_stats=1
      -artifact_prefix=${run_dir}/artifacts/
      ${run_dir}/corpus
      ${SINS_FUZZ_SEED_CORPUS}
    WORKING_DIRECTORY ${run_dir})
  math(EXPR sins_fuzz_timeout "${SINS_FUZZ_SECONDS} + 300")
  set_tests_properties(fuzz_imu_stream_60s PROPERTIES
    FIXTURES_REQUIRED fuzz_imu_stream_dirs
    TIMEOUT ${sins_fuzz_timeout}
    ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
