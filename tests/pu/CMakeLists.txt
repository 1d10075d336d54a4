stereovp_add_test(test_pu_model_core SOURCES test_pu_model_core.cpp LIBS stereovp_pu_cores LABELS pu)
# Only the model core: proves it links without the Verilated libraries.
stereovp_add_test(test_pu_model_alone SOURCES test_pu_model_alone.cpp LIBS stereovp_pu_model LABELS pu)
stereovp_add_test(test_pu_fifo_driver SOURCES test_pu_fifo_driver.cpp LIBS stereovp_pu_fifo LABELS pu)
stereovp_add_test(test_pu_module SOURCES test_pu_module.cpp LIBS stereovp_pu_sc LABELS pu SYSTEMC)
stereovp_add_test(test_pu_regs SOURCES test_pu_regs.cpp LIBS stereovp_pu_regs LABELS pu bus SYSTEMC)
