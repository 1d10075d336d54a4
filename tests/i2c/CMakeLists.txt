stereovp_add_test(test_i2c SOURCES test_i2c.cpp LIBS stereovp_i2c LABELS i2c)
