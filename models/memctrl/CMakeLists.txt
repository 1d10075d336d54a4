# Multi-port memory controller.
#   stereovp_memctrl      plain C++ (no SystemC): configuration, fast burst engine, cycle-stepped reference
#   stereovp_memctrl_tlm  the SystemC/TLM-2.0 wrapper (MemCtrl) with its initiator socket
add_library(stereovp_memctrl STATIC config.cpp engine.cpp reference.cpp)
target_include_directories(stereovp_memctrl PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_memctrl PUBLIC stereovp_fifo nlohmann_json::nlohmann_json)
target_compile_options(stereovp_memctrl PRIVATE ${STEREOVP_WARNINGS})

add_library(stereovp_memctrl_tlm STATIC memctrl.cpp)
target_link_libraries(stereovp_memctrl_tlm PUBLIC stereovp_memctrl stereovp_sram stereovp_time_sc)
target_compile_options(stereovp_memctrl_tlm PRIVATE ${STEREOVP_WARNINGS})

# The controller's register block (MMIO, register-map type "memctrl"): policy, loss flags,
# per-port bases (with their write history), geometry and enables.
add_library(stereovp_memctrl_regs STATIC memctrl_regs.cpp)
target_link_libraries(stereovp_memctrl_regs PUBLIC stereovp_memctrl stereovp_bus)
target_compile_options(stereovp_memctrl_regs PRIVATE ${STEREOVP_WARNINGS})
