# A consumer of the installed agtrack package: configure with
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<agtrack install prefix>
cmake_minimum_required(VERSION 3.16)
project(agtrack_embed LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(agtrack 0.2 CONFIG REQUIRED)

add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE agtrack::agtrack)
