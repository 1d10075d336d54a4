stereovp_add_test(test_camera_d5m SOURCES test_d5m.cpp LIBS stereovp_camera LABELS camera)
