# The golden-frames target: regenerates each scenario's committed inputs from its scenario.toml
# with `sins simulate`: rates.bin (rate frames), increments.bin (increment frames) and initial.txt
# (the start state as binary64 bit patterns). The trajectory and sensor models use the host's
# libm, so the inputs are committed and change only through this target; golden-update must
# follow.
#
#   cmake -DSINS=... -DGOLDEN_DIR=... -DSCENARIOS=a|b -DWORK=... -P frames.cmake
cmake_minimum_required(VERSION 3.25)

string(REPLACE "|" ";" SCENARIOS "${SCENARIOS}")
foreach(scenario IN LISTS SCENARIOS)
  set(dir "${GOLDEN_DIR}/${scenario}")
  foreach(kind rates increments)
    set(out "${WORK}/${scenario}/${kind}")
    execute_process(
      COMMAND ${SINS} -q simulate ${dir}/scenario.toml -o ${out} --imu-output ${kind}
      RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "golden-frames: `sins simulate ${dir}/scenario.toml` failed "
                          "(exit status ${rc}); the inputs were left as they were")
    endif()
    set(target "${dir}/${kind}.bin")
    set(before "")
    if(EXISTS "${target}")
      file(SHA256 "${target}" before)
    endif()
    file(SHA256 "${out}/imu.bin" after)
    file(COPY_FILE "${out}/imu.bin" "${target}")
    file(SIZE "${target}" size)
    if(before STREQUAL after)
      message(STATUS "unchanged ${scenario}/${kind}.bin (${size} bytes)")
    else()
      message(STATUS "written   ${scenario}/${kind}.bin (${size} bytes)")
    endif()
  endforeach()
  file(COPY_FILE "${WORK}/${scenario}/rates/initial.txt" "${dir}/initial.txt")
endforeach()
message(STATUS "golden-frames: done; run the golden-update target next")
