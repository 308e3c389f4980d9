add_executable(agtrack_app main.cpp)
set_target_properties(agtrack_app PROPERTIES OUTPUT_NAME agtrack)
target_link_libraries(agtrack_app PRIVATE agtrack agtrack_allocation_hooks agtrack_warnings)
install(TARGETS agtrack_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # the agtrack that cluster jobs call
