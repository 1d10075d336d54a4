stereovp_add_test(test_cli SOURCES test_cli.cpp LIBS stereovp_golden LABELS cli)
add_dependencies(test_cli stereovp)
