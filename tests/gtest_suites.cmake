# Registers the ctest entries of a test executable (run after each build by tests/CMakeLists.txt):
# one per folder of test sources, named PREFIX.<folder> (Unit.mpc holds every suite defined in
# tests/unit/mpc/), or one per GoogleTest suite when PREFIX is empty. A test process costs about
# 0.2 s to start (0.5 s under the sanitizers) for the shared libraries MRPT and OpenCV load, far
# more than most unit tests, so 119 suites as 119 processes spent 24 s starting; 14 folders
# spend 3 s. `ctest -R Unit.mpc` runs a folder; a suite runs alone with the executable's
# --gtest_filter.
# Usage: cmake -DTEST_EXECUTABLE=EXE -DCTEST_FILE=OUT.cmake -DWORKING_DIR=DIR -DTIMEOUT=S
#              [-DPREFIX=Unit] -P gtest_suites.cmake
set(listing_file "${CTEST_FILE}.json")
execute_process(COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests "--gtest_output=json:${listing_file}"
                OUTPUT_QUIET RESULT_VARIABLE rc TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT EXISTS "${listing_file}")
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${rc})")
endif()
file(READ "${listing_file}" listing)
string(JSON suite_count LENGTH "${listing}" testsuites)
if(suite_count EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} lists no test suite")
endif()

# Each suite's entry: its folder (the one holding the file of its first test) or its own name.
set(entries "")
math(EXPR last "${suite_count} - 1")
foreach(i RANGE ${last})
  string(JSON suite GET "${listing}" testsuites ${i} name)
  if(PREFIX)
    string(JSON file GET "${listing}" testsuites ${i} testsuite 0 file)
    get_filename_component(folder "${file}" DIRECTORY)
    get_filename_component(folder "${folder}" NAME)
    set(entry "${PREFIX}.${folder}")
  else()
    set(entry "${suite}")
  endif()
  string(MAKE_C_IDENTIFIER "${entry}" key)
  if(NOT DEFINED filter_${key})
    list(APPEND entries "${entry}")
    set(filter_${key} "${suite}.*")
  else()
    string(APPEND filter_${key} ":${suite}.*")
  endif()
endforeach()

set(content "")
foreach(entry IN LISTS entries)
  string(MAKE_C_IDENTIFIER "${entry}" key)
  string(APPEND content
         "add_test([=[${entry}]=] [=[${TEST_EXECUTABLE}]=] [=[--gtest_filter=${filter_${key}}]=])\n"
         "set_tests_properties([=[${entry}]=] PROPERTIES WORKING_DIRECTORY "
         "[=[${WORKING_DIR}]=] TIMEOUT ${TIMEOUT})\n")
endforeach()
file(WRITE "${CTEST_FILE}" "${content}")
