# For the update scripts of committed reference files (tests/golden/update.cmake,
# tests/firmware/update.cmake), in cmake -P mode:
#   sins_write_reference(FILE TEXT KEY_REGEX LABEL)
# writes TEXT to FILE unless FILE already holds exactly TEXT, prints "new" or "changed" with the
# part of the old and new text that KEY_REGEX matches (a hash, a step count), and counts the file
# in the caller's `changed` or `unchanged`.
function(sins_write_reference file text key_regex label)
  string(REGEX MATCH "${key_regex}" new_key "${text}")
  if(EXISTS "${file}")
    file(READ "${file}" old)
    if(old STREQUAL text)
      math(EXPR n "${unchanged} + 1")
      set(unchanged ${n} PARENT_SCOPE)
      return()
    endif()
    string(REGEX MATCH "${key_regex}" old_key "${old}")
    message(STATUS "changed   ${label}: ${old_key} -> ${new_key}")
  else()
    message(STATUS "new       ${label}: ${new_key}")
  endif()
  file(WRITE "${file}" "${text}")
  math(EXPR n "${changed} + 1")
  set(changed ${n} PARENT_SCOPE)
endfunction()
