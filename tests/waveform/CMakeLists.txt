# --vcd-rtl (docs/rtl.md, "RTL waveform"): the Verilated PU's own VCD read back against the run's
# results, the trace window, results unchanged by dumping, bad input.
add_test(NAME vcd_rtl
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_vcd_rtl.py $<TARGET_FILE:stereovp>)
set_tests_properties(vcd_rtl PROPERTIES LABELS "waveform;rtl" TIMEOUT 900)
