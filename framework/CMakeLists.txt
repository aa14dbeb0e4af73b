# The framework: the library every assignment links. Color, Pixel, Image, PPM and other image I/O.
# (Scene loading, the camera, the renderer and the probe harness join it with the course issue.)

add_library(raylab_framework
  src/file_io.cpp
  src/image.cpp
  src/image_file.cpp
  src/pixel.cpp
  src/ppm.cpp)
add_library(raylab::framework ALIAS raylab_framework)
raylab_target_defaults(raylab_framework)
target_include_directories(raylab_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Its numbers are compared with reference images: no FMA contraction (see cmake/RaylabFlags.cmake).
target_link_libraries(raylab_framework
  PUBLIC raylab::numerics OpenImageIO::OpenImageIO
  PRIVATE fmt::fmt)

if(RAYLAB_BUILD_TESTS)
  raylab_add_test(framework_tests
    SOURCES
      src/color_test.cpp
      src/file_io_test.cpp
      src/image_file_test.cpp
      src/image_test.cpp
      src/pixel_test.cpp
      src/ppm_test.cpp
      src/ppm_netpbm_test.cpp
      fuzz/ppm_regressions_test.cpp
    LIBS raylab::framework
    LABELS framework)
  target_compile_definitions(framework_tests PRIVATE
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
