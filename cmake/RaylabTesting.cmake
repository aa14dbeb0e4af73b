# Test helpers. Every TEST_CASE becomes its own ctest entry through Catch2's catch_discover_tests,
# so `ctest -R`, `ctest -L` and the summary speak of single cases, not of whole executables.

if(NOT RAYLAB_BUILD_TESTS AND NOT RAYLAB_DEVELOPER_TESTS)
  return()
endif()

# Catch.cmake (catch_discover_tests) ships beside Catch2Config.cmake in Debian's catch2 package.
list(APPEND CMAKE_MODULE_PATH "${Catch2_DIR}")
include(Catch)

# One Catch2 main for every test executable (Catch2 v2 is header-only: the main is compiled once).
add_library(raylab_catch_main STATIC "${CMAKE_CURRENT_LIST_DIR}/testing/catch_main.cpp")
target_link_libraries(raylab_catch_main PUBLIC Catch2::Catch2)
target_compile_features(raylab_catch_main PUBLIC cxx_std_17)

# raylab_add_test(<name> SOURCES <file>... [LIBS <target>...] [LABELS <label>])
#   A Catch2 test executable, built into build/<preset>/bin and registered case by case.
#   Every case gets the one label (ctest -L <label>); Catch2 tags select within an executable.
#   Test code may find its data through the RAYLAB_SOURCE_DIR macro (the source tree's root) and
#   writes scratch files under the working directory, which is a per-executable folder in the
#   build tree, so tests never write into the sources.
function(raylab_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABELS" "SOURCES;LIBS")
  # One label only: catch_discover_tests flattens PROPERTIES into one list, so a second label
  # would be read as a property name and silently lost.
  add_executable(${name} ${arg_SOURCES})
  raylab_target_defaults(${name})
  target_link_libraries(${name} PRIVATE raylab_catch_main ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE
    RAYLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAYLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(workdir "${CMAKE_BINARY_DIR}/test-work/${name}")
  file(MAKE_DIRECTORY "${workdir}")
  catch_discover_tests(${name}
    WORKING_DIRECTORY "${workdir}"
    PROPERTIES LABELS "${arg_LABELS}")
endfunction()

if(NOT RAYLAB_DEVELOPER_TESTS)
  return()
endif()

# The build's own behaviour: a missing dependency stops CMake with the Debian package to install.
add_test(NAME cmake.missing_dependency
  COMMAND "${CMAKE_COMMAND}" -S "${PROJECT_SOURCE_DIR}/cmake/tests/missing_dependency"
          -B "${CMAKE_BINARY_DIR}/test-work/missing_dependency")
set_tests_properties(cmake.missing_dependency PROPERTIES
  LABELS build
  PASS_REGULAR_EXPRESSION "apt-get install --no-install-recommends[ \n]+libraylab-no-such-package-dev")

# setup.sh is idempotent: on a machine it has set up (CI runs it first), it changes nothing.
add_test(NAME setup.idempotent COMMAND "${PROJECT_SOURCE_DIR}/setup.sh")
set_tests_properties(setup.idempotent PROPERTIES
  LABELS build
  PASS_REGULAR_EXPRESSION "nothing to do")
