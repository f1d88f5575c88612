# The fuzz preset's compiler, installed before project() looks for it (the preset passes this
# file as CMAKE_PROJECT_TOP_LEVEL_INCLUDES), the way the toolchain files install theirs. The
# configure step then installs the rest of the SINS_BUILD_FUZZ packages
# (cmake/SinsEnsurePackages.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/SinsEnsurePackages.cmake)
sins_ensure_package_list(clang libclang-rt-14-dev)
