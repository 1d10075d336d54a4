stereovp_add_test(test_vga_timing SOURCES test_vga_timing.cpp LIBS stereovp_vga LABELS vga TIMEOUT 60)
stereovp_add_test(test_vga_scanout SOURCES test_vga_scanout.cpp LIBS stereovp_vga LABELS vga TIMEOUT 300)
stereovp_add_test(test_vga_module SOURCES test_vga_module.cpp LIBS stereovp_vga_sc SYSTEMC LABELS vga TIMEOUT 300)
stereovp_add_test(test_vga_memctrl SOURCES test_vga_memctrl.cpp LIBS stereovp_vga stereovp_traffic stereovp_memctrl
  LABELS vga memctrl TIMEOUT 300)
stereovp_add_test(test_vga_tlm SOURCES test_vga_tlm.cpp LIBS stereovp_vga_sc stereovp_memctrl_tlm SYSTEMC
  LABELS vga memctrl TIMEOUT 300)
stereovp_add_test(test_vga_regs SOURCES test_vga_regs.cpp LIBS stereovp_vga_regs LABELS vga bus SYSTEMC TIMEOUT 120)
