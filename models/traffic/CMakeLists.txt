# Cycle-exact traffic generators and the contention study (plain C++ on the real FIFO/controller/SRAM cores).
add_library(stereovp_traffic STATIC line_schedule.cpp contention.cpp)
target_include_directories(stereovp_traffic PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_traffic PUBLIC stereovp_memctrl stereovp_fifo nlohmann_json::nlohmann_json)
target_compile_options(stereovp_traffic PRIVATE ${STEREOVP_WARNINGS})
