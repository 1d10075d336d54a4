# DE2-70 SSRAM: plain storage/timing core (no SystemC) and the TLM-2.0 target.
add_library(stereovp_sram STATIC ssram.cpp)
target_include_directories(stereovp_sram PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_sram PUBLIC stereovp_fifo stereovp_systemc)
target_compile_options(stereovp_sram PRIVATE ${STEREOVP_WARNINGS})

# The SSRAM behind its pins (plain C++), for Verilated RTL that drives them.
add_library(stereovp_sram_pins STATIC ssram_pins.cpp)
target_include_directories(stereovp_sram_pins PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_compile_options(stereovp_sram_pins PRIVATE ${STEREOVP_WARNINGS})
