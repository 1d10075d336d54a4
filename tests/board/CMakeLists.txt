stereovp_add_test(test_board_regs SOURCES test_board_regs.cpp LIBS stereovp_board_regs LABELS board bus SYSTEMC)
