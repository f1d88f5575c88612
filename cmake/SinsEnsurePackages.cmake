# Installs the Debian packages the selected build needs.
#
# Run as root, missing packages are installed with apt-get. Run as another user, configuration stops
# and prints the one apt-get line to run. On a system without dpkg nothing is checked here and the
# find_package() calls report what is missing.

function(sins_required_packages out_var)
  set(pkgs g++)
  if(SINS_BUILD_TESTS)
    list(APPEND pkgs libgtest-dev libgmock-dev libmpfr-dev gcc-arm-none-eabi
         libstdc++-arm-none-eabi-newlib clang clang-tidy cppcheck valgrind)
  endif()
  if(SINS_BUILD_BENCH)
    list(APPEND pkgs libbenchmark-dev valgrind)
  endif()
  if(SINS_BUILD_HOST)
    list(APPEND pkgs libmpfr-dev libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
         libfmt-dev gnuplot-nox)
  endif()
  if(SINS_BUILD_FUZZ)
    list(APPEND pkgs clang libclang-rt-14-dev)
  endif()
  list(APPEND pkgs ${SINS_EXTRA_PACKAGES})
  list(REMOVE_DUPLICATES pkgs)
  set(${out_var} ${pkgs} PARENT_SCOPE)
endfunction()

function(sins_missing_packages out_var)
  set(missing)
  foreach(pkg IN LISTS ARGN)
    execute_process(
      COMMAND dpkg-query -W -f=\${Status} ${pkg}
      OUTPUT_VARIABLE status ERROR_QUIET RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0 OR NOT status MATCHES "install ok installed")
      list(APPEND missing ${pkg})
    endif()
  endforeach()
  set(${out_var} ${missing} PARENT_SCOPE)
endfunction()

# Installs (as root) or asks for the given Debian packages. Toolchain files call it before
# project() so that a cross build installs its compiler and emulator the way the host build does;
# without dpkg it does nothing.
function(sins_ensure_package_list)
  find_program(SINS_DPKG_QUERY dpkg-query)
  if(NOT SINS_DPKG_QUERY)
    message(STATUS "sins: no dpkg-query here; skipping the Debian package check")
    return()
  endif()
  sins_missing_packages(missing ${ARGN})
  if(NOT missing)
    return()
  endif()
  list(JOIN missing " " missing_str)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT uid STREQUAL "0" OR (DEFINED SINS_AUTO_INSTALL_PACKAGES AND NOT SINS_AUTO_INSTALL_PACKAGES))
    message(FATAL_ERROR
      "sins: this build needs Debian packages that are not installed: ${missing_str}\n"
      "Install them, then run the same command again:\n"
      "  sudo apt-get install -y ${missing_str}")
  endif()
  message(STATUS "sins: installing missing Debian packages: ${missing_str}")
  execute_process(COMMAND apt-get update -qq RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sins: 'apt-get update' failed (exit ${rc}); check the package sources and rerun")
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env DEBIAN_FRONTEND=noninteractive
            apt-get install -y -qq --no-install-recommends ${missing}
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR
      "sins: 'apt-get install ${missing_str}' failed (exit ${rc}); run it by hand to see why")
  endif()
endfunction()

# The packages of the selected host build (sins_required_packages). Cross builds get theirs from
# their toolchain file.
function(sins_ensure_packages)
  if(CMAKE_CROSSCOMPILING)
    return()
  endif()
  sins_required_packages(pkgs)
  sins_ensure_package_list(${pkgs})
endfunction()
