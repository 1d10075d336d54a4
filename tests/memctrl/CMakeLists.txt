stereovp_add_test(test_memctrl_equiv SOURCES test_memctrl_equiv.cpp LIBS stereovp_traffic stereovp_memctrl
  LABELS memctrl TIMEOUT 300)
