# D5M camera: sensor registers and frame timing, Bayer readout of image sources, camera interface.
add_library(stereovp_camera STATIC
  d5m_registers.cpp
  d5m_sensor.cpp
  camera_interface.cpp
  d5m_pins.cpp
  image_source.cpp
)
target_include_directories(stereovp_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_camera PUBLIC stereovp_golden ${OpenCV_LIBS})
target_compile_options(stereovp_camera PRIVATE ${STEREOVP_WARNINGS})

# The camera as a SystemC module writing its async FIFO.
add_library(stereovp_camera_sc STATIC camera_module.cpp)
target_link_libraries(stereovp_camera_sc PUBLIC stereovp_camera stereovp_fifo stereovp_time_sc nlohmann_json::nlohmann_json)
target_compile_options(stereovp_camera_sc PRIVATE ${STEREOVP_WARNINGS})

# The camera interface's register block (MMIO, register-map type "camif"): capture gate and counters.
add_library(stereovp_camif_regs STATIC camif_regs.cpp)
target_link_libraries(stereovp_camif_regs PUBLIC stereovp_camera_sc stereovp_bus)
target_compile_options(stereovp_camif_regs PRIVATE ${STEREOVP_WARNINGS})
