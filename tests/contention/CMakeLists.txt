stereovp_add_test(test_contention SOURCES test_contention.cpp LIBS stereovp_traffic LABELS contention TIMEOUT 300)
