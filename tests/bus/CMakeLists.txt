stereovp_add_test(test_bus SOURCES test_bus.cpp LIBS stereovp_irq SYSTEMC LABELS bus)
