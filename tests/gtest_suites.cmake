# Registers one ctest per GoogleTest suite of a test executable (run after each build by
# tests/CMakeLists.txt): a test process costs about 0.2 s to start (0.5 s under the
# sanitizers) for the shared libraries MRPT and OpenCV load, far more than most unit tests.
# Usage: cmake -DTEST_EXECUTABLE=EXE -DCTEST_FILE=OUT.cmake -DWORKING_DIR=DIR -DTIMEOUT=S
#              -P gtest_suites.cmake
execute_process(COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests
                OUTPUT_VARIABLE listing RESULT_VARIABLE rc TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${rc})")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(content "")
set(count 0)
foreach(line IN LISTS lines)
  # Suite lines are "Suite." (typed suites add "  # TypeParam = ..."); test lines are indented.
  if(line MATCHES "^([^ ]+)\\.( |$)")
    set(suite "${CMAKE_MATCH_1}")
    string(APPEND content
           "add_test([=[${suite}]=] [=[${TEST_EXECUTABLE}]=] [=[--gtest_filter=${suite}.*]=])\n"
           "set_tests_properties([=[${suite}]=] PROPERTIES WORKING_DIRECTORY "
           "[=[${WORKING_DIR}]=] TIMEOUT ${TIMEOUT})\n")
    math(EXPR count "${count} + 1")
  endif()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} lists no test suite")
endif()
file(WRITE "${CTEST_FILE}" "${content}")
