# Co-verification of the Verilated PU against the golden matcher (no SystemC).
stereovp_add_test(test_pu_rtl
  SOURCES test_pu_rtl.cpp
  LIBS stereovp_pu_rtl stereovp_golden
  LABELS rtl
  TIMEOUT 300)

stereovp_add_test(test_cli_rtl
  SOURCES test_cli_rtl.cpp
  LIBS stereovp_pu_rtl
  LABELS rtl cli
  TIMEOUT 300)
add_dependencies(test_cli_rtl stereovp)
