# Camera configuration path, I2C side: the two-wire bus, the D5M's slave interface and the
# OpenCores i2c_master core, all plain C++ (the MMIO register block wraps the core).
add_library(stereovp_i2c STATIC
  i2c_bus.cpp
  d5m_i2c_slave.cpp
  i2c_master.cpp
)
target_include_directories(stereovp_i2c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_i2c PUBLIC stereovp_camera stereovp_time stereovp_regmap_headers stereovp_trace_probe)
target_compile_options(stereovp_i2c PRIVATE ${STEREOVP_WARNINGS})

# The I2C master's register block (MMIO, register-map type "i2c") over the core above.
add_library(stereovp_i2c_regs STATIC i2c_regs.cpp)
target_link_libraries(stereovp_i2c_regs PUBLIC stereovp_i2c stereovp_bus)
target_compile_options(stereovp_i2c_regs PRIVATE ${STEREOVP_WARNINGS})
