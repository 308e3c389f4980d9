# agtrack-engine is the whole application (main.cpp -> agtrack::runApp). agtrack is a launcher
# that answers --version / --help without loading the engine's shared libraries and execs
# agtrack-engine, next to it, for everything else (see launcher.cpp).
add_executable(agtrack_engine main.cpp)
set_target_properties(agtrack_engine PROPERTIES OUTPUT_NAME agtrack-engine)
target_link_libraries(agtrack_engine PRIVATE agtrack agtrack_allocation_hooks agtrack_warnings)

add_executable(agtrack_app launcher.cpp ${PROJECT_SOURCE_DIR}/lib/src/cli/help_text.cpp)
set_target_properties(agtrack_app PROPERTIES OUTPUT_NAME agtrack)
target_include_directories(agtrack_app PRIVATE ${PROJECT_SOURCE_DIR}/lib/include)
target_compile_definitions(agtrack_app PRIVATE AGTRACK_VERSION="${PROJECT_VERSION}")
target_link_libraries(agtrack_app PRIVATE agtrack_warnings)
add_dependencies(agtrack_app agtrack_engine)  # the launcher is useless without it
# Both go into bin/: the agtrack that cluster jobs call finds agtrack-engine beside it.
install(TARGETS agtrack_app agtrack_engine RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
