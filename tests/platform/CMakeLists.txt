stereovp_add_test(test_run SOURCES test_run.cpp LIBS stereovp_golden nlohmann_json::nlohmann_json LABELS platform
  TIMEOUT 900)
add_dependencies(test_run stereovp)
stereovp_add_test(test_board_config SOURCES test_board_config.cpp LIBS stereovp_board_config LABELS platform)
stereovp_add_test(test_board_control SOURCES test_board_control.cpp LIBS stereovp_board LABELS platform SYSTEMC)
stereovp_add_test(test_monitor SOURCES test_monitor.cpp LIBS stereovp_golden nlohmann_json::nlohmann_json LABELS platform)
add_dependencies(test_monitor stereovp)
stereovp_add_test(test_run_outputs SOURCES test_run_outputs.cpp LIBS stereovp_golden LABELS platform cli TIMEOUT 600)
add_dependencies(test_run_outputs stereovp)
