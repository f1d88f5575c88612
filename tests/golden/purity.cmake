# The bare-metal golden runner must not contain or need the heap, the C++ exception and RTTI
# runtime, or libm: every symbol the ELF defines or references is checked against those names.
#
#   cmake -DNM=<arm-none-eabi-nm> -DELF=<runner elf> -P purity.cmake
cmake_minimum_required(VERSION 3.25)

foreach(var NM ELF)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "purity.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT EXISTS "${ELF}")
  message(FATAL_ERROR "purity.cmake: no such file ${ELF}")
endif()

execute_process(
  COMMAND ${NM} "${ELF}"
  OUTPUT_VARIABLE nm_out ERROR_VARIABLE nm_err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "purity.cmake: '${NM} ${ELF}' failed (exit ${rc}):\n${nm_err}")
endif()

# Heap functions.
set(exact malloc free calloc realloc _malloc_r _free_r _calloc_r _realloc_r)
# libm: each function and its float variant (f suffix).
foreach(fn sin cos tan asin acos atan atan2 sqrt exp log pow fmod hypot floor ceil trunc round)
  list(APPEND exact ${fn} ${fn}f)
endforeach()
# Name prefixes: operator new and delete (_Znw*, _Zna*, _Zdl*, _Zda*), the C++ ABI runtime
# (__cxa_*), the exception personality and unwinder, typeinfo objects and names, and libm's
# internal implementations.
set(prefixes _Znw _Zna _Zdl _Zda __cxa_ __gxx_personality _Unwind_ _ZTI _ZTS __ieee754_)

# nm prints "<address> <type> <name>" for a defined symbol and "<type> <name>" (padded) for an
# undefined one; the name is the last field either way.
string(REPLACE "\n" ";" lines "${nm_out}")
set(checked 0)
set(offending)
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^[0-9a-fA-F ]* ([A-Za-z?-]) ([^ ]+)$")
    continue()
  endif()
  set(type "${CMAKE_MATCH_1}")
  set(name "${CMAKE_MATCH_2}")
  math(EXPR checked "${checked} + 1")
  set(bad FALSE)
  if(name IN_LIST exact)
    set(bad TRUE)
  else()
    foreach(prefix IN LISTS prefixes)
      string(FIND "${name}" "${prefix}" at)
      if(at EQUAL 0)
        set(bad TRUE)
        break()
      endif()
    endforeach()
  endif()
  if(bad)
    if(type STREQUAL "U" OR type STREQUAL "w" OR type STREQUAL "v")
      list(APPEND offending "  ${name} (referenced, nm type ${type})")
    else()
      list(APPEND offending "  ${name} (defined, nm type ${type})")
    endif()
  endif()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "purity.cmake: nm listed no symbols in ${ELF} (stripped?)")
endif()
if(offending)
  list(LENGTH offending n)
  list(JOIN offending "\n" offending_text)
  message(FATAL_ERROR
    "purity.cmake: ${ELF} has ${n} forbidden symbol(s) (heap, C++ exception/RTTI runtime or "
    "libm):\n${offending_text}")
endif()
message(STATUS "purity: ${checked} symbols of ${ELF} checked; no heap, C++ runtime or libm")
