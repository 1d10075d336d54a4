# DE2-70 SSRAM: plain storage/timing core (no SystemC) and the TLM-2.0 target.
add_library(stereovp_sram STATIC ssram.cpp)
target_include_directories(stereovp_sram PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_sram PUBLIC stereovp_fifo stereovp_systemc)
target_compile_options(stereovp_sram PRIVATE ${STEREOVP_WARNINGS})
