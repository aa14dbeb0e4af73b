# The framework: the library every assignment links. In two parts, because linking OpenImageIO
# costs every process about 0.5 s at start-up (its dependencies' initialisers), which a test
# suite of hundreds of processes and a grader running thousands of probes should not pay:
#
#   raylab::core       Color, Pixel, Image, PPM, file I/O, NotImplemented, the geometry types'
#                      framework-owned parts; no OpenImageIO
#   raylab::framework  core + every other image format through OpenImageIO (image_file.h)
# (Scene loading, the camera and the renderer are in their own section below.)

add_library(raylab_core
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

if(RAYLAB_BUILD_TESTS)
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
