stereovp_add_test(test_ssram SOURCES test_ssram.cpp LIBS stereovp_sram SYSTEMC LABELS sram TIMEOUT 60)
