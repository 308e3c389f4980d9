find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # tests build truncated rawlogs
include(GoogleTest)

set(AGTRACK_TEST_LIBS agtrack agtrack_warnings GTest::gtest
    mrpt::poses mrpt::kinematics mrpt::obs mrpt::config mrpt::io mrpt::serialization
    mrpt::system NLopt::nlopt ${OpenCV_LIBS} ZLIB::ZLIB ${ZMQ_LIBRARY})

# A GoogleTest executable from the sources matching `glob`. Its tests become ctest entries one
# per test (gtest_discover_tests), one per suite with PER_SUITE, or one per folder of sources
# with PER_FOLDER <prefix> (tests/gtest_suites.cmake: for executables of many short tests, where
# starting a process costs more than the test).
function(agtrack_test_target name glob)
  cmake_parse_arguments(PARSE_ARGV 2 arg "PER_SUITE" "PER_FOLDER" "")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${glob})
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  agtrack_precompile(${name} <gtest/gtest.h>)
  # Test code is compiled for compile time (-O1 is a quarter faster to build than -O3 and
  # keeps the same IEEE results); the library under test keeps the build type's flags.
  target_compile_options(${name} PRIVATE -O1)
  target_link_libraries(${name} PRIVATE ${AGTRACK_TEST_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ZMQ_INCLUDE_DIR})
  target_compile_definitions(${name} PRIVATE
    AGTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AGTRACK_BINARY_DIR="${PROJECT_BINARY_DIR}"
    AGTRACK_APP_PATH="$<TARGET_FILE:agtrack_app>")
  add_dependencies(${name} agtrack_app)
  if(NOT arg_PER_SUITE AND NOT arg_PER_FOLDER)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
    return()
  endif()
  set(suites ${CMAKE_CURRENT_BINARY_DIR}/${name}_suites.cmake)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:${name}> -DCTEST_FILE=${suites}
            -DWORKING_DIR=${CMAKE_CURRENT_BINARY_DIR} -DTIMEOUT=300 "-DPREFIX=${arg_PER_FOLDER}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/gtest_suites.cmake
    COMMENT "Listing the test suites of ${name}" VERBATIM)
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_include.cmake)
  file(WRITE ${include_file}
       "if(EXISTS [=[${suites}]=])\n  include([=[${suites}]=])\nelse()\n"
       "  add_test(${name}_NOT_BUILT ${name}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()

if(AGTRACK_BUILD_TESTS)
  agtrack_test_target(agtrack_unit_tests ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
                      PER_FOLDER Unit)
  agtrack_test_target(agtrack_scenario_tests ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*_test.cpp
                      PER_SUITE)
endif()

# A private single-node Slurm cluster runs a Monte Carlo study as a job array plus the merge job,
# with the scripts of doc/cluster.md (needs root and slurm-wlm + munge from .ci/install-deps).
if(AGTRACK_BUILD_TESTS)
  add_test(NAME Slurm.ShardedMonteCarloOnAJobArrayMergesToTheUnshardedTables
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh
                   $<TARGET_FILE:agtrack_app> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Slurm.ShardedMonteCarloOnAJobArrayMergesToTheUnshardedTables
                       PROPERTIES TIMEOUT 120)
endif()

if(AGTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB_RECURSE bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*_bench.cpp)
  if(bench_sources)
    add_executable(agtrack_bench ${bench_sources})
    target_link_libraries(agtrack_bench PRIVATE ${AGTRACK_TEST_LIBS} benchmark::benchmark
                                                benchmark::benchmark_main)
    target_include_directories(agtrack_bench PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  endif()
endif()

# House style: the sources must be clang-format clean (Google base, 100 columns; .clang-format).
if(AGTRACK_BUILD_TESTS)
  find_program(CLANG_FORMAT clang-format)
  if(AGTRACK_WERROR AND NOT CLANG_FORMAT)
    message(FATAL_ERROR "clang-format not found (installed by .ci/install-deps)")
  endif()
  if(CLANG_FORMAT)
    file(GLOB_RECURSE format_sources CONFIGURE_DEPENDS
         ${PROJECT_SOURCE_DIR}/lib/*.cpp ${PROJECT_SOURCE_DIR}/lib/*.hpp
         ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.cpp
         ${PROJECT_SOURCE_DIR}/tests/*.hpp)
    add_test(NAME Style.ClangFormatClean
             COMMAND ${CLANG_FORMAT} --dry-run --Werror ${format_sources})
  endif()
endif()

# The bad-input corpus (bad_input/cases.txt: the engine's main in a forked child, a sample also
# through the executable) and the output-folder races and kills (the executable), each child
# under a time and memory limit.
if(AGTRACK_BUILD_TESTS)
  agtrack_test_target(agtrack_bad_input_tests ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*.cpp
                      PER_SUITE)
  # The corpus runs the engine's main in forks of the test process (bad_input_runner.hpp), so
  # the test links what the engine links: the allocation hooks that turn an out-of-memory
  # aligned allocation inside MRPT into std::bad_alloc.
  target_link_libraries(agtrack_bad_input_tests PRIVATE agtrack_allocation_hooks)
endif()

# Fuzz targets (tests/fuzz): each replays its seed corpus and regression inputs under ctest in
# every build; with AGTRACK_FUZZ (clang) each is also a libFuzzer executable fuzz_<target>.
set(AGTRACK_FUZZ_EXTRA_SEEDS_ini ${PROJECT_SOURCE_DIR}/config)  # the shipped configs seed it too
if(AGTRACK_BUILD_TESTS)
  foreach(target ini literal text_path rawlog)
    add_executable(fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
    target_link_libraries(fuzz_replay_${target} PRIVATE agtrack agtrack_allocation_hooks
                                                        agtrack_warnings)
    add_test(NAME Fuzz.${target}.ReplaysCorpusAndRegressions
             COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
                     ${AGTRACK_FUZZ_EXTRA_SEEDS_${target}}
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
    if(AGTRACK_FUZZ)
      add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
      target_link_libraries(fuzz_${target} PRIVATE agtrack agtrack_allocation_hooks
                                                   agtrack_warnings)
      target_compile_options(fuzz_${target} PRIVATE ${AGTRACK_FUZZ_COVERAGE_FLAGS})
      target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    endif()
  endforeach()
endif()

# Live mode on loopback (tests/live): agtrack plant + agtrack live as processes, the plant killed
# mid-run, and 1000 malformed messages from live_fuzz_sender.
if(AGTRACK_BUILD_TESTS)
  add_executable(live_fuzz_sender live/live_fuzz_sender.cpp)
  target_link_libraries(live_fuzz_sender PRIVATE agtrack_warnings mrpt::obs mrpt::kinematics
                                                 mrpt::serialization mrpt::io ${ZMQ_LIBRARY})
  target_include_directories(live_fuzz_sender SYSTEM PRIVATE ${ZMQ_INCLUDE_DIR})
  # Under AddressSanitizer a live period takes longer than the 20 ms it is given (measured: 276
  # deadline misses in 1000 periods, latency p99 110 ms), so the wall-clock cases run in the
  # plain build only; the malformed-message case runs under the sanitizers too.
  if(AGTRACK_SANITIZE)
    set(live_cases fuzz)
  else()
    set(live_cases loopback kill signal fuzz)
  endif()
  foreach(case ${live_cases})
    add_test(NAME Live.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live/live_test.sh
                     $<TARGET_FILE:agtrack_app> $<TARGET_FILE:live_fuzz_sender> ${case})
    set_tests_properties(Live.${case} PROPERTIES TIMEOUT 60)
  endforeach()
  # The wall-clock cases share the cores with the other tests: their processes sleep between
  # periods and wake on time. Measured with a busy loop on each of the two cores: loopback 0
  # deadline misses, latency p99 3.1 ms; kill, three runs, stop at an input age of 0.257-0.264 s
  # against the 0.275 s allowed.
endif()

# The installed package as a consumer sees it (tests/install): install into a prefix under the
# build folder, build examples/embed against it, run it.
if(AGTRACK_BUILD_TESTS)
  # The consumer links the instrumentation runtimes the installed library was built with.
  set(embed_link_flags "")
  if(AGTRACK_SANITIZE)
    string(APPEND embed_link_flags " -fsanitize=address,undefined")
  endif()
  if(AGTRACK_FUZZ)
    string(APPEND embed_link_flags " -fsanitize=fuzzer-no-link")
  endif()
  add_test(NAME Install.EmbedExampleBuildsAndTracksAgainstTheInstalledPackage
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                   "-DLINK_FLAGS=${embed_link_flags}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_embed_test.cmake)
  set_tests_properties(Install.EmbedExampleBuildsAndTracksAgainstTheInstalledPackage
                       PROPERTIES TIMEOUT 120)
endif()

# The library's layers (lib/layers.cmake): a header of a higher layer is not found with a lower
# layer's include path, and a layer finds its own headers and those of the layers below.
if(AGTRACK_BUILD_TESTS)
  foreach(check
      "model agtrack/sim/scenario.hpp missing"
      "mpc agtrack/observer/harmonic_observer.hpp missing"
      "control agtrack/sim/closed_loop.hpp missing"
      "metrics agtrack/sim/closed_loop.hpp missing"
      "io agtrack/io/run_output.hpp missing"
      "setup agtrack/sim/scenario.hpp missing"
      "tracker agtrack/sim/plant.hpp missing"
      "sim agtrack/sim/scenario.hpp missing"
      "scenario agtrack/io/run_output.hpp missing"
      "report agtrack/sim/sweep.hpp missing"
      "scenario agtrack/sim/scenario.hpp found"
      "experiments agtrack/sim/sweep.hpp found")
    string(REPLACE " " ";" check "${check}")
    list(GET check 0 layer)
    list(GET check 1 header)
    list(GET check 2 expect)
    string(REGEX REPLACE "[/.]" "_" name "${layer}_${header}")
    add_test(NAME Layers.${name}_${expect}
             COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DHEADER=${header}
                     -DEXPECT=${expect} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layers/${name}
                     "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:agtrack_${layer},AGTRACK_INCLUDE_TREES>,|>|$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,|>"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/include_check.cmake)
  endforeach()
endif()
