# The allocation hooks replace global operator new and aligned_alloc; they go into executables
# that read untrusted rawlogs (the app, the fuzz targets), not into the library (see
# src/io/allocation_cap.hpp).
set(AGTRACK_HOOK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/io/allocation_hooks.cpp
                         ${CMAKE_CURRENT_SOURCE_DIR}/src/io/aligned_alloc_hook.cpp)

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

# The library's layers, bottom to top (doc/design.md). Each is a static library that links the
# layers it names and sees only their public headers: lib/layers.cmake builds a per-layer
# include tree of links, so a header of a higher layer is not found from a lower one and an
# upward include fails the build. AGTRACK_<layer>_SOURCES are folders of src/ and
# AGTRACK_<layer>_HEADERS folders or files of include/agtrack/ (each header in exactly one),
# both the layer's own name by default; AGTRACK_<layer>_DEPS the layers it links.
set(AGTRACK_LAYERS model reference disturbance observer mpc control metrics uav plot io setup
    tracker sim scenario report experiments cli)
set(AGTRACK_model_DOC "poses, the unicycle (eq. 1), the polar error (eqs. 4-13), actuators")
set(AGTRACK_reference_DOC "analytic and sampled references (eq. 2), the broadcast link")
set(AGTRACK_reference_DEPS model)
set(AGTRACK_disturbance_DOC "the exosystem (eq. 14) and the plant's disturbance")
set(AGTRACK_disturbance_DEPS model)
set(AGTRACK_observer_DOC "the harmonic observer (eqs. 15-19) and its feed-forward")
set(AGTRACK_observer_DEPS disturbance model)
set(AGTRACK_mpc_DOC "the MPC problem (eqs. 21-31), the NLopt backend, the fallback ladder")
set(AGTRACK_mpc_DEPS reference model)
set(AGTRACK_control_DOC "the feedback laws, the hybrid controller u = u_m - u_d, the pose filter")
set(AGTRACK_control_DEPS mpc observer reference disturbance model)
set(AGTRACK_metrics_DOC "a step's record, a run's metrics")
set(AGTRACK_metrics_DEPS control reference)
set(AGTRACK_uav_DOC "the quadrotor, its controller, missions and wind")
set(AGTRACK_uav_DEPS reference model)
set(AGTRACK_plot_DOC "figures and axes over OpenCV (nothing robot-specific)")
set(AGTRACK_io_DOC "config and the option table, path loaders, rawlog decoding")
set(AGTRACK_io_HEADERS io/config.hpp io/options.hpp io/path_loader.hpp)
set(AGTRACK_io_DEPS control reference)
set(AGTRACK_setup_DOC "the controller from a config (its beliefs only)")
set(AGTRACK_setup_DEPS io control)
set(AGTRACK_tracker_DOC "the per-period public API (doc/api.md)")
set(AGTRACK_tracker_HEADERS tracker.hpp)
set(AGTRACK_tracker_DEPS setup)
set(AGTRACK_sim_DOC "the plant (MRPT's simulator) and the closed loop")
set(AGTRACK_sim_HEADERS sim/closed_loop.hpp sim/plant.hpp)
set(AGTRACK_sim_DEPS tracker metrics)
set(AGTRACK_scenario_DOC "plant, reference and controller from a config; one run")
set(AGTRACK_scenario_HEADERS sim/scenario.hpp)
set(AGTRACK_scenario_DEPS sim setup uav io)
set(AGTRACK_report_DOC "run outputs, run tables, run plots")
set(AGTRACK_report_HEADERS io/run_output.hpp io/run_plots.hpp io/run_table.hpp)
set(AGTRACK_report_DEPS sim metrics plot io)
set(AGTRACK_experiments_DOC "compare, sweep, Monte Carlo, robustness, shards")
set(AGTRACK_experiments_HEADERS sim/batch.hpp sim/experiment.hpp sim/monte_carlo.hpp
    sim/robustness.hpp sim/shard.hpp sim/shard_store.hpp sim/sweep.hpp sim/variants.hpp)
set(AGTRACK_experiments_DEPS scenario report)
set(AGTRACK_cli_DOC "the app's commands and live mode")
set(AGTRACK_cli_SOURCES cli live)
set(AGTRACK_cli_DEPS experiments report scenario)
include(layers.cmake)

if(AGTRACK_FUZZ)  # the parsers the fuzz targets of tests/fuzz drive
  file(GLOB AGTRACK_FUZZED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
  # (a precompiled header must be built with the same instrumentation: these go without)
  set_source_files_properties(${AGTRACK_FUZZED_SOURCES} PROPERTIES
                              COMPILE_OPTIONS "${AGTRACK_FUZZ_COVERAGE_FLAGS}"
                              SKIP_PRECOMPILE_HEADERS ON)
endif()
target_sources(agtrack_io PRIVATE ${AGTRACK_EMBED_CPP})

# agtrack::agtrack: the whole library, every layer.
add_library(agtrack INTERFACE)
add_library(agtrack::agtrack ALIAS agtrack)
target_link_libraries(agtrack INTERFACE ${AGTRACK_LAYER_TARGETS})
target_include_directories(agtrack INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_library(agtrack_allocation_hooks OBJECT ${AGTRACK_HOOK_SOURCES})
target_include_directories(agtrack_allocation_hooks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(agtrack_allocation_hooks PRIVATE agtrack_warnings)

# The installed package (lib/agtrackConfig.cmake.in): a static library whose private
# dependencies a consumer links too, found there with find_dependency.
install(TARGETS agtrack ${AGTRACK_LAYER_TARGETS} EXPORT agtrackTargets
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
