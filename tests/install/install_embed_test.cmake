# Installs the build into a fresh prefix under the build folder, configures and builds
# examples/embed against that prefix alone, and runs it: a broken install or package fails.
# -D: BUILD_DIR, SOURCE_DIR, WORK_DIR, CXX_COMPILER, LAUNCHER (may be empty), LINK_FLAGS.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/agtrack include/agtrack/tracker.hpp share/agtrack/config/default.ini
          share/agtrack/doc/api.md share/agtrack/datasets/README.md)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
# No public header may pull in NLopt or OpenCV.
file(GLOB_RECURSE headers ${prefix}/include/agtrack/*.hpp)
foreach(h ${headers})
  file(STRINGS ${h} bad REGEX "#include [<\"](nlopt|opencv2)")
  if(bad)
    message(FATAL_ERROR "${h}: ${bad}")
  endif()
endforeach()

set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embed -B ${WORK_DIR}/embed
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${configure})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/embed)
run(${WORK_DIR}/embed/embed)
message(STATUS "${run_output}")
if(NOT run_output MATCHES "tracking error after 10 s: [0-9.]+ m")
  message(FATAL_ERROR "embed printed no tracking error: ${run_output}")
endif()
