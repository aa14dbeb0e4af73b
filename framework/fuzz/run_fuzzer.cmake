# Runs a libFuzzer binary for a bounded time on a scratch copy of a seed corpus (so the sources'
# corpus never changes) and fails when the fuzzer finds a crash. Called by the fuzz.* ctests:
#   cmake -DFUZZER=<binary> -DCORPUS=<seed folder> -DSCRATCH=<folder> -DSECONDS=<n>
#         [-DDICTIONARY=<libFuzzer dictionary>] -P run_fuzzer.cmake

foreach(var FUZZER CORPUS SCRATCH SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${var}=... is missing")
  endif()
endforeach()

# A fixed seed makes a run repeatable: the same build and corpus explore the same inputs.
set(seed 1)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}/corpus" "${SCRATCH}/artifacts")
file(COPY "${CORPUS}/" DESTINATION "${SCRATCH}/corpus")
set(dictionary_option "")
if(DEFINED DICTIONARY)
  set(dictionary_option "-dict=${DICTIONARY}")
endif()

execute_process(
  COMMAND "${FUZZER}"
    -seed=${seed}
    -max_total_time=${SECONDS}
    -max_len=4096
    -timeout=10
    -print_final_stats=1
    ${dictionary_option}
    -artifact_prefix=${SCRATCH}/artifacts/
    "${SCRATCH}/corpus"
  RESULT_VARIABLE result)

if(NOT result EQUAL 0)
  file(GLOB found "${SCRATCH}/artifacts/*")
  message(FATAL_ERROR
    "The fuzzer failed (exit ${result}). Its input is in:\n  ${found}\n"
    "Replay it with: ${FUZZER} <input>\n"
    "Once fixed, keep it in framework/fuzz/regressions/, named by what it caught.")
endif()
message(STATUS "The fuzzer ran ${SECONDS} s with seed ${seed} and found nothing.")
