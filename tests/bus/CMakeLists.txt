stereovp_add_test(test_bus SOURCES test_bus.cpp LIBS stereovp_irq SYSTEMC LABELS bus)
stereovp_add_test(test_firmware_runner SOURCES test_firmware_runner.cpp LIBS stereovp_firmware SYSTEMC LABELS bus)
stereovp_add_test(test_firmware_watchdog SOURCES test_firmware_watchdog.cpp LIBS stereovp_firmware SYSTEMC LABELS bus)
# Header only and without SystemC (a plain gtest binary must not link libsystemc.so).
stereovp_add_test(test_history SOURCES test_history.cpp LABELS bus)
target_include_directories(test_history PRIVATE ${PROJECT_SOURCE_DIR}/models)
