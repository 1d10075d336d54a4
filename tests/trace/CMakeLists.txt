# The trace (docs/observability.md): recorder and writers on their own, and stereovp run --trace /
# --vcd read back against stats.json (the VCD through a Python reader, vcdvcd in .venv).
stereovp_add_test(test_trace SOURCES test_trace.cpp LIBS stereovp_trace stereovp_fifo ZLIB::ZLIB LABELS trace)
stereovp_add_test(test_trace_run SOURCES test_trace_run.cpp LIBS stereovp_time nlohmann_json::nlohmann_json ZLIB::ZLIB LABELS trace
  TIMEOUT 900)
add_dependencies(test_trace_run stereovp)
add_test(NAME trace_vcd COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/check_vcd.py
  $<TARGET_FILE:stereovp>)
set_tests_properties(trace_vcd PROPERTIES LABELS "trace" TIMEOUT 900)
