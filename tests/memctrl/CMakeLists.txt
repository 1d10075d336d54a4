stereovp_add_test(test_memctrl_equiv SOURCES test_memctrl_equiv.cpp LIBS stereovp_traffic stereovp_memctrl
  LABELS memctrl TIMEOUT 300)
stereovp_add_test(test_memctrl_unit SOURCES test_memctrl_unit.cpp LIBS stereovp_memctrl LABELS memctrl)
stereovp_add_test(test_memctrl_tlm SOURCES test_memctrl_tlm.cpp LIBS stereovp_memctrl_tlm stereovp_traffic
  SYSTEMC LABELS memctrl TIMEOUT 120)
stereovp_add_test(test_memctrl_regs SOURCES test_memctrl_regs.cpp LIBS stereovp_memctrl_regs LABELS memctrl bus SYSTEMC)
