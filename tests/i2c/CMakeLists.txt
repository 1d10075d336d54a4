stereovp_add_test(test_i2c SOURCES test_i2c.cpp LIBS stereovp_i2c LABELS i2c)
stereovp_add_test(test_i2c_regs SOURCES test_i2c_regs.cpp LIBS stereovp_i2c_regs LABELS i2c bus SYSTEMC)
