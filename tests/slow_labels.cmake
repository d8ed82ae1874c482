# ctest's label "slow" for a Catch2 program's test cases tagged [slow], run after each build of
# the program (tests/CMakeLists.txt); `make test-sanitize` leaves the slow tests out:
#
#   cmake -DTEST_EXECUTABLE=<program> -DTEST_PREFIX=<ctest name prefix> -DOUTPUT=<file> -P ...
#
# OUTPUT receives a set_tests_properties() line per tagged test case, read by ctest after the
# test cases themselves (catch_discover_tests) are added.
cmake_minimum_required(VERSION 3.18)
execute_process(COMMAND "${TEST_EXECUTABLE}" "[slow]" --list-test-names-only
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
# Catch2 exits with the number of test cases listed
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${TEST_EXECUTABLE} --list-test-names-only failed: ${rc}")
endif()
string(REPLACE "\n" ";" names "${out}")
set(script "")
foreach(name IN LISTS names)
  if(NOT name STREQUAL "")
    string(APPEND script
           "set_tests_properties([==[${TEST_PREFIX}${name}]==] PROPERTIES LABELS slow)\n")
  endif()
endforeach()
file(WRITE "${OUTPUT}" "${script}")
