# The demo: what `cmake --workflow --preset demo` runs once raylab is built. It converts the
# bundled sample image and compares three candidates with it, the way the grader will compare a
# student's render with the reference, and says where everything went.
#
#   cmake -DRAYLAB=<raylab binary> -DSAMPLES=<folder> -DOUT=<folder> -P demo.cmake

foreach(var RAYLAB SAMPLES OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "demo.cmake needs -D${var}=...")
  endif()
endforeach()

file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

function(run_step title)
  message("\n== ${title}\n$ raylab ${ARGN}")
  execute_process(COMMAND "${RAYLAB}" ${ARGN}
    WORKING_DIRECTORY "${OUT}"
    RESULT_VARIABLE code)
  message("(exit ${code})")
  set(last_exit "${code}" PARENT_SCOPE)
endfunction()

run_step("Convert the reference PPM to PNG"
  convert "${SAMPLES}/reference.ppm" "${OUT}/reference.png")
if(NOT last_exit EQUAL 0)
  message(FATAL_ERROR "the demo's conversion failed")
endif()

# What each candidate must give (see samples/README.md); anything else fails the demo.
set(expected_shifted 0)
set(expected_upside-down 1)
set(expected_brighter 1)
set(failures 0)
foreach(candidate shifted upside-down brighter)
  run_step("Compare ${candidate}.png with the reference"
    diff "${SAMPLES}/reference.ppm" "${SAMPLES}/${candidate}.png"
    --heatmap "${OUT}/${candidate}-heatmap.png" --mask "${OUT}/${candidate}-mask.png")
  if(NOT last_exit STREQUAL "${expected_${candidate}}")
    message("!! expected exit ${expected_${candidate}} for ${candidate}.png")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()

message("\n== Done. The results are in ${OUT}:")
file(GLOB results RELATIVE "${OUT}" "${OUT}/*.png")
foreach(result IN LISTS results)
  message("   ${OUT}/${result}")
endforeach()
message("   (exit 0 = match, 1 = differ; expected: shifted matches, upside-down and brighter differ)")
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} comparison(s) of the demo did not give the expected verdict")
endif()
