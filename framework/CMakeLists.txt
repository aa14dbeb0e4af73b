# The framework: the library every assignment links. In two parts, because linking OpenImageIO
# costs every process about 0.5 s at start-up (its dependencies' initialisers), which a test
# suite of hundreds of processes and a grader running thousands of probes should not pay:
#
#   raylab::core       Color, Pixel, Image, PPM, file I/O, NotImplemented, the geometry types'
#                      framework-owned parts; no OpenImageIO
#   raylab::framework  core + every other image format through OpenImageIO (image_file.h)
#   raylab::toml       the strict TOML table reader every course file shares (toml_reader.h):
#                      scenes here, assignment manifests in the autograder
# (Scene loading, the camera and the renderer are in their own section below.)

add_library(raylab_core
  src/config_error.cpp
  src/file_io.cpp
  src/image.cpp
  src/not_implemented.cpp
  src/pixel.cpp
  src/ppm.cpp
  src/sphere.cpp)
add_library(raylab::core ALIAS raylab_core)
raylab_target_defaults(raylab_core)
target_include_directories(raylab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Its numbers are compared with reference images: no FMA contraction (see cmake/RaylabFlags.cmake).
target_link_libraries(raylab_core PUBLIC raylab::numerics)

add_library(raylab_framework
  src/image_file.cpp)
add_library(raylab::framework ALIAS raylab_framework)
raylab_target_defaults(raylab_framework)
target_link_libraries(raylab_framework
  PUBLIC raylab::core OpenImageIO::OpenImageIO)

add_library(raylab_toml
  src/toml_reader.cpp)
add_library(raylab::toml ALIAS raylab_toml)
raylab_target_defaults(raylab_toml)
target_link_libraries(raylab_toml
  PUBLIC raylab::core tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt)

if(RAYLAB_DEVELOPER_TESTS)
  raylab_add_test(core_tests
    SOURCES
      src/color_test.cpp
      src/file_io_test.cpp
      src/image_test.cpp
      src/pixel_test.cpp
      src/ppm_test.cpp
      src/ppm_netpbm_test.cpp
      fuzz/ppm_regressions_test.cpp
    LIBS raylab::core
    LABELS framework)
  raylab_add_test(toml_tests
    SOURCES src/toml_reader_test.cpp
    LIBS raylab::toml
    LABELS framework)
  raylab_add_test(image_file_tests
    SOURCES src/image_file_test.cpp
    LIBS raylab::framework
    LABELS framework)
  target_compile_definitions(core_tests PRIVATE
    RAYLAB_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions"
    RAYLAB_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")

  # Proves that raylab::numerics turns FMA contraction off, even where the CPU has FMA and the
  # compiler is told to use it (see cmake/RaylabFlags.cmake). Built with -mfma on x86-64 only.
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    raylab_add_test(fp_contract_test SOURCES src/fp_contract_test.cpp LIBS raylab::numerics
                    LABELS framework)
    target_compile_options(fp_contract_test PRIVATE -O2 -mfma)
  endif()
endif()

if(RAYLAB_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- Scenes and the renderer ---------------------------------------------------------------------
# raylab_renderer    scene files (TOML), the camera, the renderer, traces and render statistics.
#                    It calls the student units (Vector, Sphere::intersect, ...) but links no units
#                    library itself: an executable links it together with one flavour of the units.
# The command raylab-render and the renderer's tests link the units, which exist only once
# assignments/ is configured: they live in framework/tools/CMakeLists.txt, which the top-level
# CMakeLists.txt adds after assignments/.
find_package(Threads REQUIRED)

add_library(raylab_renderer
  src/camera.cpp
  src/needs.cpp
  src/render.cpp
  src/render_stats.cpp
  src/scene.cpp
  src/surface.cpp
  src/trace.cpp)
add_library(raylab::renderer ALIAS raylab_renderer)
raylab_target_defaults(raylab_renderer)
target_link_libraries(raylab_renderer
  PUBLIC raylab::framework raylab::numerics nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE raylab::toml fmt::fmt)
