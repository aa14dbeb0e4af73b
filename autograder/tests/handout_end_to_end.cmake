# The handout, end to end (ctest handout.builds_alone):
#   1. `raylab handout` writes it (and leak-checks it by content);
#   2. it configures and builds alone with the student preset;
#   3. its public tests fail, as not implemented;
#   4. with the solution files copied over the stubs, its tests pass and its raylab-render's
#      images of every public scene match the handout's own reference images.
#
#   cmake -DRAYLAB=<raylab> -DROOT=<course tree> -DWORK=<scratch folder> -P handout_end_to_end.cmake

foreach(var RAYLAB ROOT WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "handout_end_to_end.cmake needs -D${var}=...")
  endif()
endforeach()

set(tree "${WORK}/tree")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# run(<description> <expected: zero|nonzero> COMMAND...) in the handout's folder; keeps the output.
function(run description expected)
  message(STATUS "${description}")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${tree}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(last_output "${out}${err}" PARENT_SCOPE)
  if(expected STREQUAL "zero" AND NOT code EQUAL 0)
    message(FATAL_ERROR "${description}: exit ${code}\n${out}\n${err}")
  elseif(expected STREQUAL "nonzero" AND code EQUAL 0)
    message(FATAL_ERROR "${description}: succeeded, but it must fail\n${out}\n${err}")
  endif()
endfunction()

execute_process(COMMAND "${RAYLAB}" handout "${tree}" --root "${ROOT}" RESULT_VARIABLE code
  OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "raylab handout failed (exit ${code}):\n${out}${err}")
endif()
message(STATUS "${out}")
foreach(secret solutions autograder/hidden autograder/examples)
  if(EXISTS "${tree}/${secret}")
    message(FATAL_ERROR "the handout holds ${secret}")
  endif()
endforeach()

run("configure the handout alone with the student preset" zero "${CMAKE_COMMAND}" --preset student)
run("build it" zero "${CMAKE_COMMAND}" --build --preset student)
run("its public tests fail, as not implemented" nonzero "${CMAKE_CTEST_COMMAND}" --preset student)
if(NOT last_output MATCHES "is not implemented yet")
  message(FATAL_ERROR "the handout's tests failed, but not as 'not implemented':\n${last_output}")
endif()
if(last_output MATCHES "SIGSEGV|SIGABRT|Subprocess aborted|Exception: SegFault")
  message(FATAL_ERROR "a handout test crashed instead of failing cleanly:\n${last_output}")
endif()

# A student who writes exactly the solutions: copy them over the stubs.
file(GLOB_RECURSE solution_files RELATIVE "${ROOT}/solutions" "${ROOT}/solutions/*.cpp")
foreach(file IN LISTS solution_files)
  if(NOT EXISTS "${tree}/assignments/${file}")
    message(FATAL_ERROR "solutions/${file} has no stub assignments/${file} in the handout")
  endif()
  file(COPY_FILE "${ROOT}/solutions/${file}" "${tree}/assignments/${file}")
endforeach()
run("rebuild with the solutions in place" zero "${CMAKE_COMMAND}" --build --preset student)
run("its public tests pass" zero "${CMAKE_CTEST_COMMAND}" --preset student)

file(GLOB scenes RELATIVE "${tree}/assignments" "${tree}/assignments/*/scenes/*.toml")
list(LENGTH scenes scene_count)
if(scene_count EQUAL 0)
  message(FATAL_ERROR "the handout has no public scenes")
endif()
foreach(scene IN LISTS scenes)
  string(REGEX REPLACE "/scenes/.*" "" assignment "${scene}")
  get_filename_component(name "${scene}" NAME_WE)
  set(image "${WORK}/${assignment}-${name}.png")
  run("render ${scene}" zero "${tree}/build/student/bin/raylab-render"
      "assignments/${scene}" -o "${image}")
  run("compare ${scene} with its reference" zero "${tree}/build/student/bin/raylab" diff
      "reference_images/${assignment}/${name}.png" "${image}")
endforeach()
message(STATUS "the handout builds alone, fails as not implemented, and with the solutions "
               "passes its tests and matches ${scene_count} references")
