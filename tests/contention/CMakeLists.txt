stereovp_add_test(test_contention SOURCES test_contention.cpp LIBS stereovp_traffic LABELS contention TIMEOUT 300)
stereovp_add_test(test_contention_cli SOURCES test_contention_cli.cpp LIBS nlohmann_json::nlohmann_json
  LABELS contention cli TIMEOUT 300)
add_dependencies(test_contention_cli stereovp)
