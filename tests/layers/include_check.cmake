# One layer-boundary check (tests/CMakeLists.txt, Layers.*): compiles a file that includes
# HEADER with the include path of one layer target (INCLUDES, separated by |) and checks the outcome EXPECT:
# "found" (it compiles) or "missing" (the header is not found: an upward include).
set(source ${WORK_DIR}/include_check.cpp)
file(MAKE_DIRECTORY ${WORK_DIR})
file(WRITE ${source} "#include \"${HEADER}\"\nint main() { return 0; }\n")
string(REPLACE "|" ";" INCLUDES "${INCLUDES}")
set(flags)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${COMPILER} -std=c++17 -fsyntax-only ${flags} ${source}
                RESULT_VARIABLE result ERROR_VARIABLE errors OUTPUT_QUIET)
if(EXPECT STREQUAL "found")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${HEADER} should compile with the include path of its layer:\n${errors}")
  endif()
elseif(result EQUAL 0)
  message(FATAL_ERROR "${HEADER} compiled: the layer below it can include it")
elseif(NOT errors MATCHES "${HEADER}: No such file or directory" AND  # gcc
       NOT errors MATCHES "'${HEADER}' file not found")  # clang
  message(FATAL_ERROR "${HEADER} failed for another reason than not being found:\n${errors}")
else()
  message(STATUS "${HEADER} is not visible from this layer, as it should be")
endif()
