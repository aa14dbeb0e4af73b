# The autograder: the trusted side. Nothing here ever links student code.
#   raylab_grading  the library: the image comparison, the manifests, running programs, the
#                   reference images and the handout (the grader itself comes with its issue)
#   raylab          the command line: convert, diff, refs, handout (grade, check, stability later)

add_library(raylab_grading
  src/handout.cpp
  src/image_diff.cpp
  src/manifest.cpp
  src/process.cpp
  src/references.cpp)
add_library(raylab::grading ALIAS raylab_grading)
raylab_target_defaults(raylab_grading)
target_include_directories(raylab_grading PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(raylab_grading
  PUBLIC raylab::framework nlohmann_json::nlohmann_json
  PRIVATE raylab::toml fmt::fmt)

add_executable(raylab
  cli/main.cpp
  cli/convert_command.cpp
  cli/diff_command.cpp
  cli/handout_command.cpp
  cli/refs_command.cpp)
raylab_target_defaults(raylab)
target_link_libraries(raylab PRIVATE raylab::grading CLI11::CLI11 fmt::fmt)
target_compile_definitions(raylab PRIVATE
  RAYLAB_VERSION="${PROJECT_VERSION}"
  RAYLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(RAYLAB_DEVELOPER_TESTS)
  raylab_add_test(grading_tests
    SOURCES src/handout_test.cpp src/image_diff_test.cpp src/manifest_test.cpp
            src/process_test.cpp
    LIBS raylab::grading
    LABELS autograder)
  # The unit files in the order assignments/CMakeLists.txt registers them ("a1-vectors/vector.cpp",
  # ...), which the manifests' student lists must follow. Joined with ',': a ';' would split the
  # definition in two.
  get_property(raylab_unit_files GLOBAL PROPERTY RAYLAB_UNIT_FILES)
  list(JOIN raylab_unit_files "," raylab_unit_files_joined)
  target_compile_definitions(grading_tests PRIVATE
    RAYLAB_UNIT_FILES="${raylab_unit_files_joined}")
  # The command line, run as a user runs it: exit codes, messages, files written or not.
  raylab_add_test(cli_tests
    SOURCES cli/convert_command_test.cpp cli/diff_command_test.cpp cli/cli_test_support.cpp
    LIBS raylab::framework
    LABELS cli)
  target_compile_definitions(cli_tests PRIVATE RAYLAB_CLI="$<TARGET_FILE:raylab>")
  target_include_directories(cli_tests PRIVATE src)  # test_images.h
  add_dependencies(cli_tests raylab)
endif()

if(RAYLAB_DEVELOPER_TESTS AND RAYLAB_FLAVOR STREQUAL "solution")
  # The references are what the solutions render now: a change that alters an image without
  # new references (raylab refs) fails here.
  add_test(NAME refs.check
    COMMAND raylab refs --check --renderer "$<TARGET_FILE:raylab-render>"
            --scratch "${CMAKE_BINARY_DIR}/test-work/refs-check")
  set_tests_properties(refs.check PROPERTIES LABELS refs TIMEOUT 600)

  # The handout, end to end: written and leak-checked, built alone with the student preset,
  # its tests failing as not implemented; then with the solutions copied in, its tests passing
  # and its renders matching its references.
  add_test(NAME handout.builds_alone
    COMMAND "${CMAKE_COMMAND}" "-DRAYLAB=$<TARGET_FILE:raylab>" "-DROOT=${PROJECT_SOURCE_DIR}"
            "-DWORK=${CMAKE_BINARY_DIR}/test-work/handout"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/handout_end_to_end.cmake")
  set_tests_properties(handout.builds_alone PROPERTIES LABELS handout TIMEOUT 1800)
endif()

# The demo (README's quick start: cmake --workflow --preset demo): convert and compare the bundled
# sample images, and render the public scenes and compare them with their references. Solution
# flavour only: with the stubs the scenes cannot render.
if(RAYLAB_FLAVOR STREQUAL "solution")
  # (cmake -P reads -D only before -P, so each use adds -DOUT= and then the script.)
  set(raylab_demo_command "${CMAKE_COMMAND}" "-DRAYLAB=$<TARGET_FILE:raylab>"
      "-DRENDER=$<TARGET_FILE:raylab-render>" "-DROOT=${PROJECT_SOURCE_DIR}"
      "-DSAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/demo/samples")
  set(raylab_demo_script "${CMAKE_CURRENT_SOURCE_DIR}/demo/demo.cmake")
  add_custom_target(demo
    COMMAND ${raylab_demo_command} "-DOUT=${CMAKE_BINARY_DIR}/demo" -P "${raylab_demo_script}"
    DEPENDS raylab raylab-render
    USES_TERMINAL
    COMMENT "raylab demo: the bundled samples and the public scenes")
  if(RAYLAB_DEVELOPER_TESTS AND RAYLAB_FLAVOR STREQUAL "solution")
    # The demo itself is a test: each sample and each public scene must give its verdict.
    add_test(NAME demo.samples
      COMMAND ${raylab_demo_command} "-DOUT=${CMAKE_BINARY_DIR}/test-work/demo" -P "${raylab_demo_script}")
    set_tests_properties(demo.samples PROPERTIES LABELS demo)
  endif()
endif()
