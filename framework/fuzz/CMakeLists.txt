# The libFuzzer targets (the PPM reader, the scene loader), and bounded fuzz runs with ctest.
#
#   ppm_fuzz / fuzz.ppm_reader       the PPM reader, seeded from corpus/
#   scene_fuzz / fuzz.scene_loader   the scene loader, seeded from scene_corpus/
#   Each ctest (LABELS fuzz) fuzzes for RAYLAB_FUZZ_SECONDS with a fixed seed on a scratch copy
#   of its corpus and fails when the fuzzer finds a crash, whose input it leaves in the scratch
#   folder (copy it to regressions/, named by what it hit).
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

# raylab_add_fuzzer(<target> TEST <ctest name> SOURCES <file>... CORPUS <folder>
#                   [DICTIONARY <file>] [LIBS <target>...])
#   A libFuzzer binary built from the given sources (framework sources are compiled in directly
#   with the fuzzer's flags: the framework library links OpenImageIO, which no parser needs and
#   the fuzzer does not want), and a ctest that runs it for RAYLAB_FUZZ_SECONDS with a fixed
#   seed on a scratch copy of CORPUS (run_fuzzer.cmake), failing when it finds a crash.
set(framework_dir "${PROJECT_SOURCE_DIR}/framework")
# libFuzzer stops itself after RAYLAB_FUZZ_SECONDS; the margin covers start-up and the copy.
math(EXPR raylab_fuzz_timeout "${RAYLAB_FUZZ_SECONDS} + 120")
function(raylab_add_fuzzer target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TEST;CORPUS;DICTIONARY" "SOURCES;LIBS")
  add_executable(${target} ${arg_SOURCES})
  raylab_target_defaults(${target})
  target_include_directories(${target} PRIVATE "${framework_dir}/include")
  target_link_libraries(${target} PRIVATE ${arg_LIBS})
  target_compile_options(${target} PRIVATE ${raylab_fuzz_flags})
  target_link_options(${target} PRIVATE ${raylab_fuzz_flags})
  set(dictionary "")
  if(arg_DICTIONARY)
    set(dictionary "-DDICTIONARY=${arg_DICTIONARY}")
  endif()
  add_test(NAME ${arg_TEST}
    COMMAND ${CMAKE_COMMAND}
      -DFUZZER=$<TARGET_FILE:${target}>
      -DCORPUS=${arg_CORPUS}
      -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/${target}_run
      ${dictionary}
      -DSECONDS=${RAYLAB_FUZZ_SECONDS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(${arg_TEST} PROPERTIES LABELS fuzz TIMEOUT ${raylab_fuzz_timeout})
endfunction()

# The PPM reader: read_ppm on every input, checking its invariants (see ppm_fuzz.cpp).
raylab_add_fuzzer(ppm_fuzz TEST fuzz.ppm_reader
  SOURCES ppm_fuzz.cpp
    ${framework_dir}/src/ppm.cpp
    ${framework_dir}/src/file_io.cpp
    ${framework_dir}/src/image.cpp
    ${framework_dir}/src/pixel.cpp
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus
  DICTIONARY ${CMAKE_CURRENT_SOURCE_DIR}/ppm.dict)

# The scene loader: TOML through toml++, then raylab's checks (see scene_fuzz.cpp).
raylab_add_fuzzer(scene_fuzz TEST fuzz.scene_loader
  SOURCES scene_fuzz.cpp
    ${framework_dir}/src/scene.cpp
    ${framework_dir}/src/toml_reader.cpp
    ${framework_dir}/src/config_error.cpp
    ${framework_dir}/src/file_io.cpp
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/scene_corpus
  LIBS tomlplusplus::tomlplusplus fmt::fmt)
