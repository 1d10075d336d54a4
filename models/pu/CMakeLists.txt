# The PU core interface (PuCore), word packing and frame timing: plain C++, no Verilator.
add_library(stereovp_pu_core STATIC pu_core.cpp)
target_include_directories(stereovp_pu_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_pu_core PUBLIC stereovp_golden ${OpenCV_LIBS})
target_include_directories(stereovp_pu_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(stereovp_pu_core PRIVATE ${STEREOVP_WARNINGS})

# The fast core: the golden matcher behind the RTL's pins (same control, same timing). No
# Verilator: builds and links without the Verilated libraries.
add_library(stereovp_pu_model STATIC pu_model_core.cpp)
target_link_libraries(stereovp_pu_model PUBLIC stereovp_pu_core stereovp_golden)
target_compile_options(stereovp_pu_model PRIVATE ${STEREOVP_WARNINGS})

# The Verilated core and its direct C++ driver (PuRtlDirect, run_frame; no SystemC).
add_library(stereovp_pu_rtl STATIC pu_rtl_core.cpp pu_rtl_direct.cpp)
target_link_libraries(stereovp_pu_rtl PUBLIC stereovp_pu_core stereovp_pu_verilated)
target_compile_options(stereovp_pu_rtl PRIVATE ${STEREOVP_WARNINGS})
# Verilator's runtime headers are not warning-clean under -Wextra.
target_include_directories(stereovp_pu_rtl SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)

# make_pu_core(arch, "rtl" | "model"): both cores.
add_library(stereovp_pu_cores STATIC pu_cores.cpp)
target_link_libraries(stereovp_pu_cores PUBLIC stereovp_pu_model stereovp_pu_rtl)
target_compile_options(stereovp_pu_cores PRIVATE ${STEREOVP_WARNINGS})

# The PU on its three async FIFOs (lazily clocked by the FIFOs' demand; no SystemC).
add_library(stereovp_pu_fifo STATIC pu_fifo_driver.cpp)
target_link_libraries(stereovp_pu_fifo PUBLIC stereovp_pu_cores stereovp_fifo)
target_compile_options(stereovp_pu_fifo PRIVATE ${STEREOVP_WARNINGS})

# The PU as a SystemC module (frame-done event for the board's interrupt line).
add_library(stereovp_pu_sc STATIC pu_module.cpp)
target_link_libraries(stereovp_pu_sc PUBLIC stereovp_pu_fifo stereovp_time_sc)
target_compile_options(stereovp_pu_sc PRIVATE ${STEREOVP_WARNINGS})

# The PU's register block (MMIO, register-map type "pu"): start checks, frame releases, counters.
add_library(stereovp_pu_regs STATIC pu_regs.cpp)
target_link_libraries(stereovp_pu_regs PUBLIC stereovp_pu_fifo stereovp_memctrl stereovp_bus)
target_compile_options(stereovp_pu_regs PRIVATE ${STEREOVP_WARNINGS})
