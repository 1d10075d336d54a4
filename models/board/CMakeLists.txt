# Board-level blocks: the board's register block (switches, LEDs, timer, ID, torn-frame counter)
# and the torn-frame check of the PU's input it reports.
add_library(stereovp_board_regs STATIC board_regs.cpp torn_frames.cpp)
target_include_directories(stereovp_board_regs PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_board_regs PUBLIC stereovp_bus stereovp_sram)
target_compile_options(stereovp_board_regs PRIVATE ${STEREOVP_WARNINGS})
