# Included by host_reference.cmake and update.cmake: the host's per-step reference of one input
# and preset, `sins navigate INPUT --scenario SCENARIO --nav-frames` with the seed scheme, and its
# .steps text from the checker.
#
#   sins_firmware_reference(<sins> <checker> <scenario> <input> <preset> <work dir> <case> <out var>)
function(sins_firmware_reference sins checker scenario input preset work case out_var)
  file(REMOVE_RECURSE "${work}")
  execute_process(
    COMMAND ${sins} -q navigate ${input} --scenario ${scenario} -o ${work} --nav-frames
            --preset ${preset} --scheme seed
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${case}: `sins navigate --nav-frames` failed (exit ${rc}):\n${out}${err}")
  endif()
  execute_process(
    COMMAND ${checker} steps ${work}/nav-frames.bin ${case}
    OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${case}: the checker could not list the steps (exit ${rc}):\n${err}")
  endif()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()
