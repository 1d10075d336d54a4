stereovp_add_test(test_copy_engine SOURCES test_copy_engine.cpp LIBS stereovp_copy_engine stereovp_memctrl
  LABELS traffic bus SYSTEMC)
