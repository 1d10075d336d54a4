stereovp_add_test(test_camera_d5m SOURCES test_d5m.cpp LIBS stereovp_camera LABELS camera)
stereovp_add_test(test_camif_regs SOURCES test_camif_regs.cpp LIBS stereovp_camif_regs LABELS camera bus SYSTEMC)
