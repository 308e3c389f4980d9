cmake_minimum_required(VERSION 3.16)
project(agtrack VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(AGTRACK_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(AGTRACK_BUILD_TESTS "Build unit and scenario tests" ON)
option(AGTRACK_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
option(AGTRACK_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AGTRACK_FUZZ "Also build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
option(AGTRACK_PRECOMPILED_HEADERS "Precompile the standard, Eigen and GoogleTest headers" ON)

# The headers nearly every translation unit parses, precompiled once per target (a plain
# build from scratch: 6m06 -> 5m20 on 2 cores).
set(AGTRACK_PCH_HEADERS <algorithm> <cmath> <filesystem> <functional> <map> <memory> <sstream>
    <stdexcept> <string> <vector> <Eigen/Core> <Eigen/Cholesky> <Eigen/LU>)
function(agtrack_precompile target)
  if(AGTRACK_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${AGTRACK_PCH_HEADERS} ${ARGN})
  endif()
endfunction()

# Sanitizers apply to every target (library, app, tests) so that the whole ctest runs under them;
# an undefined-behaviour report aborts instead of printing and going on.
if(AGTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_definitions(AGTRACK_SANITIZE=1)
endif()
if(AGTRACK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AGTRACK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for the fuzzers' feedback goes on the code they fuzz only (the
  # input parsers of lib/src/io, lib/CMakeLists.txt) and the fuzz executables add the driver:
  # on the whole library it made the sanitizer ctest several times slower (a comparison
  # callback in every Eigen loop).
  set(AGTRACK_FUZZ_COVERAGE_FLAGS -fsanitize=fuzzer-no-link)
endif()

# Warnings apply to our own targets only (see agtrack_warnings below).
add_library(agtrack_warnings INTERFACE)
target_compile_options(agtrack_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(AGTRACK_WERROR)
  target_compile_options(agtrack_warnings INTERFACE -Werror)
endif()

find_package(Threads REQUIRED)  # batch runs (compare, sweep, Monte Carlo)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
# Debian ships OpenCVConfig.cmake only in the libopencv-dev metapackage (all of OpenCV); the
# three component -dev packages we install have headers and libraries but no config file.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
  find_path(OpenCV_INCLUDE_DIRS opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  set(OpenCV_LIBS)
  foreach(comp core imgproc imgcodecs)
    find_library(OpenCV_${comp}_LIBRARY opencv_${comp} REQUIRED)
    list(APPEND OpenCV_LIBS ${OpenCV_${comp}_LIBRARY})
  endforeach()
  message(STATUS "OpenCV (components): ${OpenCV_INCLUDE_DIRS}")
endif()
foreach(mod poses kinematics obs config io serialization system)
  find_package(mrpt-${mod} 2.5 REQUIRED)
endforeach()
# ZeroMQ (libzmq3-dev) for agtrack live / agtrack plant; linked by absolute path, so the
# installed package's consumers need no find module for it.
find_path(ZMQ_INCLUDE_DIR zmq.h REQUIRED)
find_library(ZMQ_LIBRARY zmq REQUIRED)

add_subdirectory(lib)
add_subdirectory(app)

# Shipped data and docs (share/agtrack), and a Debian package of the install (cpack -G DEB).
install(DIRECTORY config datasets doc DESTINATION ${CMAKE_INSTALL_DATADIR}/agtrack)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/agtrack)
install(DIRECTORY examples/embed DESTINATION ${CMAKE_INSTALL_DATADIR}/agtrack/examples)
set(CPACK_PACKAGE_NAME agtrack)
set(CPACK_PACKAGE_CONTACT "agtrack maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "MPC ground tracking of a quadrotor by a differential-drive robot (library, app, CMake package)")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the app's run-time libraries
# The static library's consumers compile against these.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libeigen3-dev, libnlopt-cxx-dev, libmrpt-poses-dev, libmrpt-kinematics-dev, \
libmrpt-obs-dev, libmrpt-config-dev, libmrpt-io-dev, libmrpt-serialization-dev, \
libmrpt-system-dev, libopencv-core-dev, libopencv-imgproc-dev, libopencv-imgcodecs-dev")
include(CPack)

if(AGTRACK_BUILD_TESTS OR AGTRACK_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
