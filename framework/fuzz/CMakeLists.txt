# The libFuzzer targets (the PPM reader, the scene loader), and bounded fuzz runs with ctest.
#
#   ppm_fuzz          read_ppm on every input, checking its invariants (see ppm_fuzz.cpp)
#   fuzz.ppm_reader   ctest, LABELS fuzz: RAYLAB_FUZZ_SECONDS of fuzzing with a fixed seed on a
#                     scratch copy of corpus/; fails when the fuzzer finds a crash, whose input it
#                     leaves in the scratch folder (copy it to regressions/, named by what it hit)
#
# Needs clang (libFuzzer ships with it: Debian's clang-14 and libclang-rt-14-dev). Configure with
#   CXX=clang++-14 cmake -S . -B build/fuzz -DRAYLAB_FUZZ=ON

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "RAYLAB_FUZZ needs clang for libFuzzer, but the C++ compiler is ${CMAKE_CXX_COMPILER_ID} "
    "(${CMAKE_CXX_COMPILER}).\n"
    "Configure a fresh build folder with clang, e.g.\n"
    "  CXX=clang++-14 cmake -S ${PROJECT_SOURCE_DIR} -B build/fuzz -DRAYLAB_FUZZ=ON\n"
    "(Debian packages: clang-14 libclang-rt-14-dev), or turn RAYLAB_FUZZ off.")
endif()

# libFuzzer's driver and coverage, AddressSanitizer for memory errors, UBSan for undefined
# behaviour (overflow, bad shifts, bad casts); UBSan reports abort, so the fuzzer sees them.
set(raylab_fuzz_flags
  -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all
  -fno-omit-frame-pointer)

# The framework sources the reader needs, compiled with the fuzzer's flags (the framework library
# itself links OpenImageIO, which the PPM code does not use and the fuzzer does not want).
set(framework_dir "${PROJECT_SOURCE_DIR}/framework")
add_executable(ppm_fuzz
  ppm_fuzz.cpp
  ${framework_dir}/src/ppm.cpp
  ${framework_dir}/src/file_io.cpp
  ${framework_dir}/src/image.cpp
  ${framework_dir}/src/pixel.cpp)
raylab_target_defaults(ppm_fuzz)
target_include_directories(ppm_fuzz PRIVATE "${framework_dir}/include")
target_compile_options(ppm_fuzz PRIVATE ${raylab_fuzz_flags})
target_link_options(ppm_fuzz PRIVATE ${raylab_fuzz_flags})

# The ctest run (the top-level CMakeLists.txt enables testing when RAYLAB_FUZZ is on).
add_test(NAME fuzz.ppm_reader
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:ppm_fuzz>
    -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/ppm_reader_run
    -DDICTIONARY=${CMAKE_CURRENT_SOURCE_DIR}/ppm.dict
    -DSECONDS=${RAYLAB_FUZZ_SECONDS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
# libFuzzer stops itself after RAYLAB_FUZZ_SECONDS; the margin covers start-up and the copy.
math(EXPR raylab_fuzz_timeout "${RAYLAB_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz.ppm_reader PROPERTIES
  LABELS fuzz
  TIMEOUT ${raylab_fuzz_timeout})

# The scene loader (TOML through toml++, then raylab's checks), with the same flags and run.
add_executable(scene_fuzz
  scene_fuzz.cpp
  ${framework_dir}/src/scene.cpp
  ${framework_dir}/src/toml_reader.cpp
  ${framework_dir}/src/config_error.cpp
  ${framework_dir}/src/file_io.cpp)
raylab_target_defaults(scene_fuzz)
target_include_directories(scene_fuzz PRIVATE "${framework_dir}/include")
target_link_libraries(scene_fuzz PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
target_compile_options(scene_fuzz PRIVATE ${raylab_fuzz_flags})
target_link_options(scene_fuzz PRIVATE ${raylab_fuzz_flags})
add_test(NAME fuzz.scene_loader
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:scene_fuzz>
    -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/scene_corpus
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scene_loader_run
    -DSECONDS=${RAYLAB_FUZZ_SECONDS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz.scene_loader PROPERTIES
  LABELS fuzz
  TIMEOUT ${raylab_fuzz_timeout})
