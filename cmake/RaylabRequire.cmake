# Functions that find a dependency or stop CMake with the Debian package that provides it.
# cmake/tests/missing_dependency proves the message (ctest: cmake.missing_dependency).

# raylab_require(<Package> DEBIAN <debian-package> [VERSION <v>] [TARGET <imported target>])
#   find_package(<Package> CONFIG) and stop with the Debian package name when it is not there.
function(raylab_require package)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "DEBIAN;VERSION;TARGET" "")
  find_package(${package} ${arg_VERSION} CONFIG QUIET)
  if(NOT ${package}_FOUND OR (arg_TARGET AND NOT TARGET ${arg_TARGET}))
    set(wanted "${package}")
    if(arg_VERSION)
      string(APPEND wanted " ${arg_VERSION} or newer")
    endif()
    message(FATAL_ERROR
      "raylab needs ${wanted}, which CMake did not find.\n"
      "Install it with:  sudo apt-get install --no-install-recommends ${arg_DEBIAN}\n"
      "(or run ./setup.sh, which installs everything the build and the tests need).")
  endif()
  message(STATUS "raylab: ${package} ${${package}_VERSION} (Debian package ${arg_DEBIAN})")
endfunction()

# raylab_require_program(<VAR> <program> DEBIAN <debian-package>)
#   find_program for a tool the tests use as an oracle; stops CMake when it is missing.
function(raylab_require_program var program)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "DEBIAN" "")
  find_program(${var} ${program})
  if(NOT ${var})
    message(FATAL_ERROR
      "raylab's tests need the program '${program}', which CMake did not find.\n"
      "Install it with:  sudo apt-get install --no-install-recommends ${arg_DEBIAN}\n"
      "(or run ./setup.sh; or configure with -DRAYLAB_DEVELOPER_TESTS=OFF to skip the developer tests).")
  endif()
endfunction()
