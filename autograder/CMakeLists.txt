# The autograder: the trusted side. Nothing here ever links student code.
#   raylab_grading  the library: the image comparison (more with the grader issue)
#   raylab          the command line: convert, diff (grade, check, handout, refs, stability later)

add_library(raylab_grading
  src/image_diff.cpp)
add_library(raylab::grading ALIAS raylab_grading)
raylab_target_defaults(raylab_grading)
target_include_directories(raylab_grading PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(raylab_grading
  PUBLIC raylab::framework nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

add_executable(raylab
  cli/main.cpp
  cli/convert_command.cpp
  cli/diff_command.cpp)
raylab_target_defaults(raylab)
target_link_libraries(raylab PRIVATE raylab::grading CLI11::CLI11 fmt::fmt)
target_compile_definitions(raylab PRIVATE RAYLAB_VERSION="${PROJECT_VERSION}")

if(RAYLAB_BUILD_TESTS)
  raylab_add_test(grading_tests
    SOURCES src/image_diff_test.cpp
    LIBS raylab::grading
    LABELS autograder)
  # The command line, run as a user runs it: exit codes, messages, files written or not.
  raylab_add_test(cli_tests
    SOURCES cli/convert_command_test.cpp cli/diff_command_test.cpp cli/cli_test_support.cpp
    LIBS raylab::framework
    LABELS cli)
  target_compile_definitions(cli_tests PRIVATE RAYLAB_CLI="$<TARGET_FILE:raylab>")
  add_dependencies(cli_tests raylab)
endif()

# The demo on the bundled sample images (README's quick start): cmake --workflow --preset demo
add_custom_target(demo
  COMMAND "${CMAKE_COMMAND}" "-DRAYLAB=$<TARGET_FILE:raylab>"
          "-DSAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples/samples"
          "-DOUT=${CMAKE_BINARY_DIR}/demo"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/examples/demo.cmake"
  DEPENDS raylab
  USES_TERMINAL
  COMMENT "raylab demo: convert and compare the bundled sample images")

if(RAYLAB_BUILD_TESTS)
  # The demo itself is a test: each sample must give its documented verdict.
  add_test(NAME demo.samples
    COMMAND "${CMAKE_COMMAND}" "-DRAYLAB=$<TARGET_FILE:raylab>"
            "-DSAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples/samples"
            "-DOUT=${CMAKE_BINARY_DIR}/test-work/demo"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/examples/demo.cmake")
  set_tests_properties(demo.samples PROPERTIES LABELS "cli;demo")
endif()
