# Multi-port memory controller: configuration, fast burst engine, cycle-stepped reference, SystemC wrapper.
add_library(stereovp_memctrl STATIC config.cpp engine.cpp reference.cpp memctrl.cpp)
target_include_directories(stereovp_memctrl PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_memctrl PUBLIC stereovp_fifo stereovp_sram stereovp_systemc nlohmann_json::nlohmann_json)
target_compile_options(stereovp_memctrl PRIVATE ${STEREOVP_WARNINGS})
