file(GLOB_RECURSE AGTRACK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The allocation hooks replace global operator new and aligned_alloc; they go into executables
# that read untrusted rawlogs (the app, the fuzz targets), not into the library (see
# src/io/allocation_cap.hpp).
set(AGTRACK_HOOK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/io/allocation_hooks.cpp
                         ${CMAKE_CURRENT_SOURCE_DIR}/src/io/aligned_alloc_hook.cpp)
list(REMOVE_ITEM AGTRACK_SOURCES ${AGTRACK_HOOK_SOURCES})

# config/default.ini is compiled in, so `agtrack run` works without a config argument and the
# embedded default can never drift from the shipped file.
set(AGTRACK_DEFAULT_INI ${PROJECT_SOURCE_DIR}/config/default.ini)
set(AGTRACK_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_config.cpp)
add_custom_command(
  OUTPUT ${AGTRACK_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${AGTRACK_DEFAULT_INI} -DOUTPUT=${AGTRACK_EMBED_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  DEPENDS ${AGTRACK_DEFAULT_INI} ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  COMMENT "Embedding config/default.ini")

add_library(agtrack ${AGTRACK_SOURCES} ${AGTRACK_EMBED_CPP})
if(AGTRACK_FUZZ)  # the parsers the fuzz targets of tests/fuzz drive
  file(GLOB AGTRACK_FUZZED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
  # (a precompiled header must be built with the same instrumentation: these go without)
  set_source_files_properties(${AGTRACK_FUZZED_SOURCES} PROPERTIES
                              COMPILE_OPTIONS "${AGTRACK_FUZZ_COVERAGE_FLAGS}"
                              SKIP_PRECOMPILE_HEADERS ON)
endif()
add_library(agtrack::agtrack ALIAS agtrack)
agtrack_precompile(agtrack)
target_include_directories(agtrack
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(agtrack PUBLIC AGTRACK_VERSION="${PROJECT_VERSION}")
target_link_libraries(agtrack
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE $<BUILD_INTERFACE:agtrack_warnings> NLopt::nlopt ${OpenCV_LIBS}
          mrpt::poses mrpt::kinematics mrpt::obs mrpt::config mrpt::io mrpt::serialization
          mrpt::system ${ZMQ_LIBRARY})
target_include_directories(agtrack SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ZMQ_INCLUDE_DIR})

add_library(agtrack_allocation_hooks OBJECT ${AGTRACK_HOOK_SOURCES})
target_include_directories(agtrack_allocation_hooks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(agtrack_allocation_hooks PRIVATE agtrack_warnings)

# The installed package (lib/agtrackConfig.cmake.in): a static library whose private
# dependencies a consumer links too, found there with find_dependency.
install(TARGETS agtrack EXPORT agtrackTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/agtrack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(AGTRACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/agtrack)
install(EXPORT agtrackTargets NAMESPACE agtrack:: DESTINATION ${AGTRACK_CMAKE_DIR})
# OpenCV found through its config file is found again by the consumer; found as component
# libraries (Debian without libopencv-dev), their absolute paths are in the exported targets.
if(OpenCV_FOUND)
  set(AGTRACK_FIND_OPENCV "find_dependency(OpenCV COMPONENTS core imgproc imgcodecs)")
else()
  set(AGTRACK_FIND_OPENCV "# OpenCV: linked by absolute library paths (no OpenCVConfig.cmake)")
endif()
configure_package_config_file(agtrackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/agtrackConfig.cmake INSTALL_DESTINATION ${AGTRACK_CMAKE_DIR})
# 0.x: a minor version may break the API, so 0.2 accepts 0.2.y only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/agtrackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/agtrackConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/agtrackConfigVersion.cmake
        DESTINATION ${AGTRACK_CMAKE_DIR})
