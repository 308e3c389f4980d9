# The layer targets of lib/CMakeLists.txt: agtrack_<layer> for each of AGTRACK_LAYERS.
#
# Each layer's public headers are linked into build/lib/layers/<layer>/agtrack/... and that tree
# is the layer's PUBLIC include directory. A layer thus sees its own headers and those of the
# layers it links (transitively), never one above it: `#include "agtrack/sim/scenario.hpp"` in
# the model layer fails with "No such file or directory" (clang: "file not found"). Sources see lib/src for the private headers
# of their own and lower layers.

set(agtrack_include_root ${CMAKE_CURRENT_SOURCE_DIR}/include/agtrack)
file(GLOB_RECURSE agtrack_all_headers CONFIGURE_DEPENDS RELATIVE ${agtrack_include_root}
     ${agtrack_include_root}/*.hpp)
set(agtrack_assigned_headers)
set(AGTRACK_LAYER_TARGETS)
set(agtrack_layers_below)
# doc/design.md's layer table, written to the build tree (test Docs.LayerTableMatchesTheBuild).
set(agtrack_layer_table "| layer | what | sources (lib/src/) | public headers (include/agtrack/) | links |\n|---|---|---|---|---|\n")

foreach(layer IN LISTS AGTRACK_LAYERS)
  set(target agtrack_${layer})
  foreach(dep IN LISTS AGTRACK_${layer}_DEPS)
    if(NOT dep IN_LIST agtrack_layers_below)
      message(FATAL_ERROR "layer ${layer} links ${dep}, which is not below it in AGTRACK_LAYERS")
    endif()
  endforeach()

  if(NOT DEFINED AGTRACK_${layer}_SOURCES)
    set(AGTRACK_${layer}_SOURCES ${layer})
  endif()
  if(NOT DEFINED AGTRACK_${layer}_HEADERS)
    set(AGTRACK_${layer}_HEADERS ${layer})
  endif()

  # The include tree: a link per header folder or file.
  set(tree ${CMAKE_CURRENT_BINARY_DIR}/layers/${layer})
  file(REMOVE_RECURSE ${tree})
  foreach(entry IN LISTS AGTRACK_${layer}_HEADERS)
    set(source ${agtrack_include_root}/${entry})
    if(NOT EXISTS ${source})
      message(FATAL_ERROR "layer ${layer}: include/agtrack/${entry} does not exist")
    endif()
    get_filename_component(parent ${tree}/agtrack/${entry} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${source} ${tree}/agtrack/${entry} SYMBOLIC)
    if(IS_DIRECTORY ${source})
      file(GLOB_RECURSE in_folder RELATIVE ${agtrack_include_root} ${source}/*.hpp)
    else()
      set(in_folder ${entry})
    endif()
    foreach(header IN LISTS in_folder)
      if(header IN_LIST agtrack_assigned_headers)
        message(FATAL_ERROR "include/agtrack/${header} is in two layers (lib/CMakeLists.txt)")
      endif()
      list(APPEND agtrack_assigned_headers ${header})
    endforeach()
  endforeach()

  set(sources)
  foreach(folder IN LISTS AGTRACK_${layer}_SOURCES)
    file(GLOB_RECURSE in_folder CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp)
    list(APPEND sources ${in_folder})
  endforeach()
  list(REMOVE_ITEM sources ${AGTRACK_HOOK_SOURCES})

  add_library(${target} STATIC ${sources})
  add_library(agtrack::${target} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${tree}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(${target} PUBLIC AGTRACK_VERSION="${PROJECT_VERSION}")
  set(layer_deps)
  set(AGTRACK_${layer}_TREES ${tree})  # what its sources see: its tree and those below
  foreach(dep IN LISTS AGTRACK_${layer}_DEPS)
    list(APPEND layer_deps agtrack_${dep})
    list(APPEND AGTRACK_${layer}_TREES ${AGTRACK_${dep}_TREES})
  endforeach()
  list(REMOVE_DUPLICATES AGTRACK_${layer}_TREES)
  set_target_properties(${target} PROPERTIES AGTRACK_INCLUDE_TREES "${AGTRACK_${layer}_TREES}")
  target_link_libraries(${target}
    PUBLIC ${layer_deps} Eigen3::Eigen Threads::Threads
    PRIVATE $<BUILD_INTERFACE:agtrack_warnings> NLopt::nlopt ${OpenCV_LIBS}
            mrpt::poses mrpt::kinematics mrpt::obs mrpt::config mrpt::io mrpt::serialization
            mrpt::system ${ZMQ_LIBRARY})
  target_include_directories(${target} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ZMQ_INCLUDE_DIR})
  if(AGTRACK_LAYER_TARGETS)  # one precompiled header for all layers (same flags)
    if(AGTRACK_PRECOMPILED_HEADERS)
      target_precompile_headers(${target} REUSE_FROM agtrack_model)
    endif()
  else()
    agtrack_precompile(${target})
  endif()
  string(REPLACE ";" ", " table_sources "${AGTRACK_${layer}_SOURCES}")
  string(REPLACE ";" ", " table_headers "${AGTRACK_${layer}_HEADERS}")
  string(REPLACE ";" ", " table_deps "${AGTRACK_${layer}_DEPS}")
  string(APPEND agtrack_layer_table
         "| ${layer} | ${AGTRACK_${layer}_DOC} | ${table_sources} | ${table_headers} | ${table_deps} |\n")
  list(APPEND AGTRACK_LAYER_TARGETS ${target})
  list(APPEND agtrack_layers_below ${layer})
endforeach()

foreach(header IN LISTS agtrack_all_headers)
  if(NOT header IN_LIST agtrack_assigned_headers)
    message(FATAL_ERROR "include/agtrack/${header} is in no layer: add it to one in "
                        "lib/CMakeLists.txt (AGTRACK_<layer>_HEADERS)")
  endif()
endforeach()

file(WRITE ${CMAKE_BINARY_DIR}/doc/layers.md "${agtrack_layer_table}")
