# Cycle-exact traffic generators and the contention study (plain C++ on the real FIFO/controller/SRAM cores).
add_library(stereovp_traffic STATIC line_schedule.cpp contention.cpp)
target_include_directories(stereovp_traffic PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_traffic PUBLIC stereovp_memctrl stereovp_fifo nlohmann_json::nlohmann_json)
target_compile_options(stereovp_traffic PRIVATE ${STEREOVP_WARNINGS})

# The spare ports' copy engine with its register block (MMIO, register-map type "spare").
add_library(stereovp_copy_engine STATIC copy_engine.cpp)
target_include_directories(stereovp_copy_engine PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_copy_engine PUBLIC stereovp_fifo stereovp_bus)
target_compile_options(stereovp_copy_engine PRIVATE ${STEREOVP_WARNINGS})
