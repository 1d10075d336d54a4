# VGA 640x480@60: timing and scan-out from its read-port FIFO (plain C++, no SystemC: plain gtest
# executables may link it), and the thin SystemC wrapper in a library of its own (libsystemc.so
# brings its own main()).
add_library(stereovp_vga STATIC vga_timing.cpp vga_scanout.cpp)
target_include_directories(stereovp_vga PUBLIC ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_vga PUBLIC stereovp_fifo stereovp_golden nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(stereovp_vga SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(stereovp_vga PRIVATE ${STEREOVP_WARNINGS})

add_library(stereovp_vga_sc STATIC vga_module.cpp)
target_link_libraries(stereovp_vga_sc PUBLIC stereovp_vga stereovp_time_sc)
target_compile_options(stereovp_vga_sc PRIVATE ${STEREOVP_WARNINGS})

# The VGA's register block (MMIO, register-map type "vga"): DISPLAY with its history, counters.
add_library(stereovp_vga_regs STATIC vga_regs.cpp)
target_link_libraries(stereovp_vga_regs PUBLIC stereovp_vga stereovp_bus)
target_compile_options(stereovp_vga_regs PRIVATE ${STEREOVP_WARNINGS})
