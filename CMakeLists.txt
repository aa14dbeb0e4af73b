# raylab: one build for the framework, the assignments, the solutions, the autograder and the docs.
# The presets in CMakePresets.json pick a flavour (student stubs or instructors' solutions) and the
# checks (tests, warnings as errors, sanitizers, fuzzing); see README.md.
cmake_minimum_required(VERSION 3.25)

project(raylab
  VERSION 0.1.0
  DESCRIPTION "A course kit for a first ray tracing course"
  LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# --- Options (every one is set by a preset; the defaults suit a plain `cmake -B build`) ----------
set(RAYLAB_FLAVOR "solution" CACHE STRING
  "Which bodies the student-facing units get: 'student' (stubs that throw NotImplemented) or 'solution' (the instructors' code)")
set_property(CACHE RAYLAB_FLAVOR PROPERTY STRINGS student solution)
option(RAYLAB_BUILD_TESTS "Build the assignments' public tests (what students run) and register them with ctest" ON)
option(RAYLAB_DEVELOPER_TESTS "Also build the tests of the framework, the renderer and the autograder (the dev preset)" OFF)
option(RAYLAB_WARNINGS_AS_ERRORS "Turn every compiler warning of raylab's own code into an error" OFF)
option(RAYLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAYLAB_FUZZ "Build the libFuzzer targets (needs clang) and register bounded fuzz runs with ctest" OFF)
set(RAYLAB_FUZZ_SECONDS "60" CACHE STRING "How long each registered fuzz run may take, in seconds")

if(NOT RAYLAB_FLAVOR MATCHES "^(student|solution)$")
  message(FATAL_ERROR "RAYLAB_FLAVOR is '${RAYLAB_FLAVOR}'; it must be 'student' or 'solution'.")
endif()

# Every executable of every preset lands in build/<preset>/bin, libraries beside it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

if(RAYLAB_BUILD_TESTS OR RAYLAB_DEVELOPER_TESTS OR RAYLAB_FUZZ)
  enable_testing()
endif()

include(RaylabDependencies)
include(RaylabFlags)
include(RaylabTesting)

add_subdirectory(framework)
include(RaylabAssignment)
add_subdirectory(assignments)
add_subdirectory(framework/tools)  # raylab-render and the renderer's tests: they link the units
add_subdirectory(autograder)       # after assignments/: its tests read the units' registry
