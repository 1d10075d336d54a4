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

# The DE2-70 top's Quartus settings against its port list (every port bit one pin, every assigned
# name a port, no location twice), and each rule shown to catch a broken .qsf.
add_test(NAME board_pins COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/board_pins_check.py --self-test ${PROJECT_SOURCE_DIR})
set_tests_properties(board_pins PROPERTIES LABELS "rtl;board" TIMEOUT 120)
