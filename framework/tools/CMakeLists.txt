# raylab-render and the renderer's tests. Added from the top-level CMakeLists.txt after
# assignments/, because everything here links a flavour of the units.
#
# raylab-render          the command, with the configured flavour (raylab::units)
# raylab-render-student  (solution flavour only) the same command over the stubs, for the tests
#                        that prove a stub is reported as exit 3 and never as a crash

# raylab_render_executable(<target> <units library> <flavour name>)
function(raylab_render_executable target units flavour)
  add_executable(${target} raylab_render.cpp)
  raylab_target_defaults(${target})
  target_link_libraries(${target} PRIVATE raylab::renderer ${units} CLI11::CLI11 fmt::fmt)
  target_compile_definitions(${target} PRIVATE
    RAYLAB_VERSION="${PROJECT_VERSION}"
    RAYLAB_UNITS_FLAVOR="${flavour}"
    RAYLAB_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
endfunction()

raylab_render_executable(raylab-render raylab::units ${RAYLAB_FLAVOR})

if(RAYLAB_FLAVOR STREQUAL "solution")
  raylab_render_executable(raylab-render-student raylab_units_student student)
endif()

# The renderer's tests need working units, so they are built against the solutions only (in the
# student preset raylab::units are the student's own, possibly unfinished, code).
if(RAYLAB_DEVELOPER_TESTS AND RAYLAB_FLAVOR STREQUAL "solution")
  raylab_add_test(renderer_tests
    SOURCES
      ../src/camera_test.cpp
      ../src/render_test.cpp
      ../src/scene_test.cpp
      ../src/scenes_test.cpp
      raylab_render_test.cpp
      ${PROJECT_SOURCE_DIR}/autograder/cli/cli_test_support.cpp
    LIBS raylab::renderer raylab::units nlohmann_json::nlohmann_json
    LABELS renderer)
  target_include_directories(renderer_tests PRIVATE ${PROJECT_SOURCE_DIR}/autograder/cli)
  target_compile_definitions(renderer_tests PRIVATE
    RAYLAB_RENDER="$<TARGET_FILE:raylab-render>"
    # cli_test_support.cpp (shared with the raylab command's tests) wants a default program:
    RAYLAB_CLI="$<TARGET_FILE:raylab-render>"
    RAYLAB_RENDER_STUDENT="$<TARGET_FILE:raylab-render-student>")
  add_dependencies(renderer_tests raylab-render raylab-render-student)

  # "Leave out what a scene does not need", proved end to end: two renderers over mixed units,
  # every unit solved except the plane code (a2's plane.cpp stub) in one and the sphere code (a3's
  # sphere.cpp stub) in the other. A sphere scene must render with plane stubs, a plane scene with
  # sphere stubs.
  foreach(variant IN ITEMS planes spheres)
    if(variant STREQUAL "planes")
      raylab_units_mix(raylab_units_stub_${variant} STUBS a2-rays-planes/plane.cpp)
    else()
      raylab_units_mix(raylab_units_stub_${variant} STUBS a3-spheres/sphere.cpp)
    endif()
    raylab_render_executable(raylab-render-stub-${variant} raylab_units_stub_${variant}
                             "solution except ${variant}")
    add_dependencies(renderer_tests raylab-render-stub-${variant})
  endforeach()
  target_compile_definitions(renderer_tests PRIVATE
    RAYLAB_RENDER_STUB_PLANES="$<TARGET_FILE:raylab-render-stub-planes>"
    RAYLAB_RENDER_STUB_SPHERES="$<TARGET_FILE:raylab-render-stub-spheres>")
endif()
