# The units students write, in two flavours, and their public tests.
#
#   raylab_units_student   the stubs, assignments/<aN>/<file>: every body throws raylab::NotImplemented
#   raylab_units_solution  the instructors' bodies, solutions/<aN>/<file> (only where solutions/
#                          exists: a student's handout has no such folder)
#   raylab::units          the one of the two that RAYLAB_FLAVOR picks; everything that runs the
#                          units (public tests, the renderer, the probe) links this alias
#
# Both libraries define the same functions, so no executable may link both: a target links
# raylab::units, or (only the stub checks below) raylab_units_student by name.
#
# Included from the top-level CMakeLists.txt after the framework; assignments/CMakeLists.txt then
# calls raylab_add_assignment once per assignment.

set(RAYLAB_SOLUTIONS_DIR "${PROJECT_SOURCE_DIR}/solutions")
if(IS_DIRECTORY "${RAYLAB_SOLUTIONS_DIR}")
  set(RAYLAB_HAVE_SOLUTIONS ON)
else()
  set(RAYLAB_HAVE_SOLUTIONS OFF)
endif()

if(RAYLAB_FLAVOR STREQUAL "solution" AND NOT RAYLAB_HAVE_SOLUTIONS)
  message(FATAL_ERROR
    "RAYLAB_FLAVOR is 'solution', but this tree has no solutions/ folder (a student's handout "
    "never has one). Build your own code with the student preset:\n"
    "  cmake --preset student && cmake --build --preset student\n"
    "(or pass -DRAYLAB_FLAVOR=student to a plain cmake configure).")
endif()

# The script that checks a stub-linked test executable; see raylab_add_assignment.
set(RAYLAB_CHECK_STUBS_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/testing/check_stubs_fail.cmake")

# raylab_units_library(<target>)
#   One flavour of the units: a static library that links the framework's core (the geometry
#   headers, NotImplemented, Sphere's constructor) and the numerics rules publicly: its users
#   compile against the same headers and must round the same way. The core, not all of
#   raylab::framework, so that the unit tests and the grader's probes, thousands of short
#   processes, do not pay OpenImageIO's start-up.
function(raylab_units_library target)
  add_library(${target} STATIC)
  raylab_target_defaults(${target})
  target_link_libraries(${target} PUBLIC raylab::core raylab::numerics)
endfunction()

raylab_units_library(raylab_units_student)
if(RAYLAB_HAVE_SOLUTIONS)
  raylab_units_library(raylab_units_solution)
endif()
add_library(raylab::units ALIAS raylab_units_${RAYLAB_FLAVOR})

#[=======================================================================[.rst:
raylab_add_assignment(<name> UNITS <file>... TESTS <file>...)

  <name>    the assignment's folder under assignments/, e.g. a1-vectors
  UNITS     the files a student writes, relative to assignments/<name>/ (e.g. vector.cpp). The
            stub assignments/<name>/<file> joins raylab_units_student; the instructors' version
            solutions/<name>/<file> (the same file name) joins raylab_units_solution.
  TESTS     the public tests, relative to assignments/<name>/ (e.g. tests/vector_test.cpp).

  With RAYLAB_BUILD_TESTS on it builds:

  <name>_tests        the public tests linked with raylab::units, every TEST_CASE its own ctest
                      entry, labelled <name>. In the student preset this runs the
                      student's own code; in the dev preset, the solutions.
  <name>_tests_stubs  only when RAYLAB_FLAVOR is solution: the same tests linked with the stubs,
                      registered as the single ctest <name>.stubs_fail_as_not_implemented
                      (labels <name> and stubs). It passes when every test case, run on its own,
                      fails, says "is not implemented yet" and does not crash. So the tests pass
                      on the reference and fail on an empty handout, and a test that a stub
                      passes (one that checks nothing) is caught.

  Test cases tagged [types] check only what the compiler decides (the affine rules of Point and
  Vector, with static assertions); they pass as soon as the file compiles, stubs or not, and the
  stub check leaves them out.

  Public tests may include "testing/unit_test_support.h" (assignments/testing/: matchers and
  printers for Vector and Point).
#]=======================================================================]
function(raylab_add_assignment name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "UNITS;TESTS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "raylab_add_assignment(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_UNITS)
    message(FATAL_ERROR "raylab_add_assignment(${name}): UNITS names no file")
  endif()

  set(stub_dir "${PROJECT_SOURCE_DIR}/assignments/${name}")
  set(solution_dir "${RAYLAB_SOLUTIONS_DIR}/${name}")
  foreach(file IN LISTS arg_UNITS)
    if(NOT EXISTS "${stub_dir}/${file}")
      message(FATAL_ERROR "raylab_add_assignment(${name}): the stub ${stub_dir}/${file} is missing")
    endif()
    target_sources(raylab_units_student PRIVATE "${stub_dir}/${file}")
    set_property(GLOBAL APPEND PROPERTY RAYLAB_UNIT_FILES "${name}/${file}")
    if(RAYLAB_HAVE_SOLUTIONS)
      if(NOT EXISTS "${solution_dir}/${file}")
        message(FATAL_ERROR
          "raylab_add_assignment(${name}): the solution ${solution_dir}/${file} is missing "
          "(every stub needs a solution of the same file name)")
      endif()
      target_sources(raylab_units_solution PRIVATE "${solution_dir}/${file}")
    endif()
  endforeach()

  if(NOT RAYLAB_BUILD_TESTS OR NOT arg_TESTS)
    return()
  endif()

  list(TRANSFORM arg_TESTS PREPEND "${stub_dir}/" OUTPUT_VARIABLE test_sources)

  raylab_add_test(${name}_tests
    SOURCES ${test_sources}
    LIBS raylab::units
    LABELS ${name})
  target_include_directories(${name}_tests PRIVATE "${PROJECT_SOURCE_DIR}/assignments")

  if(RAYLAB_FLAVOR STREQUAL "solution")
    # Not raylab_add_test: its cases must not become ctest entries of their own (they fail, on
    # purpose); the one entry below runs them all through the check script.
    add_executable(${name}_tests_stubs ${test_sources})
    raylab_target_defaults(${name}_tests_stubs)
    target_link_libraries(${name}_tests_stubs PRIVATE raylab_catch_main raylab_units_student)
    target_include_directories(${name}_tests_stubs PRIVATE "${PROJECT_SOURCE_DIR}/assignments")
    target_compile_definitions(${name}_tests_stubs PRIVATE
      RAYLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      RAYLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
    set(workdir "${CMAKE_BINARY_DIR}/test-work/${name}_tests_stubs")
    file(MAKE_DIRECTORY "${workdir}")
    add_test(NAME ${name}.stubs_fail_as_not_implemented
      COMMAND "${CMAKE_COMMAND}"
              "-DEXECUTABLE=$<TARGET_FILE:${name}_tests_stubs>"
              "-DEXCLUDE_TAG=[types]"
              -P "${RAYLAB_CHECK_STUBS_SCRIPT}"
      WORKING_DIRECTORY "${workdir}")
    set_tests_properties(${name}.stubs_fail_as_not_implemented PROPERTIES
      LABELS "${name};stubs"
      TIMEOUT 120)
  endif()
endfunction()

#[=======================================================================[.rst:
raylab_units_mix(<target> STUBS <name>/<file>...)

  A units library in which the files named (e.g. a2-rays-planes/plane.cpp) are the stubs and
  every other unit file that raylab_add_assignment registered is the solution. For tests that
  prove a scene never calls the units it does not need. Solution flavour only; call it after
  assignments/ is configured.
#]=======================================================================]
function(raylab_units_mix target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "STUBS")
  get_property(unit_files GLOBAL PROPERTY RAYLAB_UNIT_FILES)
  foreach(stub IN LISTS arg_STUBS)
    if(NOT stub IN_LIST unit_files)
      message(FATAL_ERROR "raylab_units_mix(${target}): ${stub} is not a unit file (${unit_files})")
    endif()
  endforeach()
  set(sources "")
  foreach(file IN LISTS unit_files)
    if(file IN_LIST arg_STUBS)
      list(APPEND sources "${PROJECT_SOURCE_DIR}/assignments/${file}")
    else()
      list(APPEND sources "${RAYLAB_SOLUTIONS_DIR}/${file}")
    endif()
  endforeach()
  raylab_units_library(${target})
  target_sources(${target} PRIVATE ${sources})
endfunction()
