# The demo: what `cmake --workflow --preset demo` runs once raylab is built. It converts the
# bundled sample image and compares three candidates with it, the way the grader will compare a
# student's render with the reference; then it renders every public scene of the course with the
# solutions and compares each with its reference image; and it says where everything went.
#
#   cmake -DRAYLAB=<raylab> -DRENDER=<raylab-render> -DROOT=<tree> -DSAMPLES=<folder>
#         -DOUT=<folder> -P demo.cmake

foreach(var RAYLAB RENDER ROOT SAMPLES OUT)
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

# The course's public scenes, rendered with the solutions and compared with the references.
file(GLOB scenes RELATIVE "${ROOT}/assignments" "${ROOT}/assignments/*/scenes/*.toml")
set(rendered 0)
foreach(scene IN LISTS scenes)
  string(REGEX REPLACE "/scenes/.*" "" assignment "${scene}")
  get_filename_component(name "${scene}" NAME_WE)
  file(MAKE_DIRECTORY "${OUT}/scenes/${assignment}")
  set(image "${OUT}/scenes/${assignment}/${name}.png")
  execute_process(COMMAND "${RENDER}" "${ROOT}/assignments/${scene}" -o "${image}"
    RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE render_error)
  if(NOT code EQUAL 0)
    message("!! raylab-render ${scene}: exit ${code}\n${render_error}")
    math(EXPR failures "${failures} + 1")
    continue()
  endif()
  execute_process(COMMAND "${RAYLAB}" diff "${ROOT}/reference_images/${assignment}/${name}.png" "${image}"
    RESULT_VARIABLE code OUTPUT_VARIABLE verdict)
  string(REGEX REPLACE "\n.*" "" verdict "${verdict}")
  message("   ${assignment}/${name}: ${verdict}")
  if(NOT code EQUAL 0)
    math(EXPR failures "${failures} + 1")
  endif()
  math(EXPR rendered "${rendered} + 1")
endforeach()
message("== Rendered ${rendered} public scenes with the solutions and compared them with reference_images/")

message("\n== Done. The results are in ${OUT}:")
file(GLOB results RELATIVE "${OUT}" "${OUT}/*.png")
foreach(result IN LISTS results)
  message("   ${OUT}/${result}")
endforeach()
message("   ${OUT}/scenes/<assignment>/<scene>.png (the renders)")
message("   (samples: exit 0 = match, 1 = differ; expected: shifted matches, upside-down and "
        "brighter differ; every scene must match its reference)")
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} step(s) of the demo did not give the expected verdict")
endif()
