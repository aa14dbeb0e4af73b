# Checks that a Catch2 test executable built against the stubs fails the right way.
#
#   cmake -DEXECUTABLE=<file> [-DEXCLUDE_TAG=<tag>] -P check_stubs_fail.cmake
#
# Every test case (but those tagged EXCLUDE_TAG, which check only types) is run on its own, and
# each must
#   - exit with a non-zero code (it failed), not be killed by a signal,
#   - print "is not implemented yet" (it failed because a stub threw raylab::NotImplemented, not
#     because the test itself is wrong),
#   - show no crash signature (Catch2's "FATAL ERROR" with SIGSEGV, SIGABRT, SIGFPE, ... or an
#     exception escaping to std::terminate).
# Run case by case, one test that a stub passes (a test that checks nothing) cannot hide behind
# the others. Used by raylab_add_assignment (cmake/RaylabAssignment.cmake) for
# <assignment>.stubs_fail_as_not_implemented.

cmake_minimum_required(VERSION 3.25)  # the policies of the project, in script mode too

if(NOT EXECUTABLE OR NOT EXISTS "${EXECUTABLE}")
  message(FATAL_ERROR "check_stubs_fail: EXECUTABLE '${EXECUTABLE}' does not exist")
endif()

set(spec "")
if(EXCLUDE_TAG)
  set(spec "~${EXCLUDE_TAG}")
endif()

execute_process(
  COMMAND "${EXECUTABLE}" --list-test-names-only ${spec}
  RESULT_VARIABLE list_result
  OUTPUT_VARIABLE names
  ERROR_VARIABLE list_errors
  TIMEOUT 30)
# Catch2 v2 returns the number of listed cases from a --list command; anything that is not a
# number is a crash.
if(NOT list_result MATCHES "^[0-9]+$")
  message(FATAL_ERROR "check_stubs_fail: listing the test cases crashed (${list_result}):\n${list_errors}")
endif()

string(REPLACE "\r" "" names "${names}")
# A list of lines; ';' in a test name would split it, so refuse such names outright.
if(names MATCHES ";")
  message(FATAL_ERROR "check_stubs_fail: a test case name contains ';'; rename it")
endif()
string(REPLACE "\n" ";" names "${names}")
list(FILTER names EXCLUDE REGEX "^[ \t]*$")
list(LENGTH names count)
if(count EQUAL 0)
  message(FATAL_ERROR "check_stubs_fail: ${EXECUTABLE} lists no test case to run")
endif()

set(crash_signature "FATAL ERROR|SIGSEGV|SIGABRT|SIGFPE|SIGILL|SIGBUS|terminate called|Segmentation fault|Aborted")
set(problems "")
foreach(name IN LISTS names)
  # Catch2 reads its argument as a test spec: a backslash escapes the characters that mean
  # something there (',' separates, '[' starts a tag, '*' is a wildcard, '~' negates, '"' quotes).
  string(REGEX REPLACE "([],[*~\"\\\\])" "\\\\\\1" escaped "${name}")
  execute_process(
    COMMAND "${EXECUTABLE}" "${escaped}"
    RESULT_VARIABLE result
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output
    TIMEOUT 30)
  if(NOT result MATCHES "^[0-9]+$")
    string(APPEND problems "  '${name}': did not exit normally (${result})\n")
  elseif(result EQUAL 0)
    string(APPEND problems "  '${name}': passed with the stubs (a test must call what it checks)\n")
  elseif(output MATCHES "No test cases matched|No tests ran")
    string(APPEND problems "  '${name}': could not be selected by name\n")
  elseif(output MATCHES "(${crash_signature})")
    string(APPEND problems "  '${name}': crashed (${CMAKE_MATCH_1}):\n${output}\n")
  elseif(NOT output MATCHES "is not implemented yet")
    string(APPEND problems
      "  '${name}': failed, but not because a stub threw NotImplemented:\n${output}\n")
  endif()
endforeach()

if(problems)
  message(FATAL_ERROR "check_stubs_fail: with the stubs, some test cases of ${EXECUTABLE} do not "
                      "fail as not implemented:\n${problems}")
endif()
message(STATUS "All ${count} test cases fail as not implemented, without a crash.")
