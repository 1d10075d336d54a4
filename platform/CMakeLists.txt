# The board top, its configuration and the stereovp CLI.
add_executable(stereovp
  main.cpp
  cmd_scene.cpp
  cmd_match.cpp
  cmd_contention.cpp
  cmd_run.cpp
  board.cpp
  board_firmware.cpp
  config.cpp
  firmware_loader.cpp
  logging.cpp
)
target_link_libraries(stereovp PRIVATE stereovp_golden CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(stereovp PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp PRIVATE stereovp_traffic)  # contention study
target_link_libraries(stereovp PRIVATE stereovp_pu_rtl)  # match --impl rtl
target_link_libraries(stereovp PRIVATE stereovp_camera_sc stereovp_memctrl_tlm stereovp_sram stereovp_vga_sc
  stereovp_pu_sc stereovp_systemc)  # the board
target_link_libraries(stereovp PRIVATE stereovp_firmware stereovp_i2c)  # firmware on the board
# Firmware shared objects (platform/firmware_loader.h): dlopen, and the HAL exported to them.
set(STEREOVP_HAL_EXPORTS ${PROJECT_SOURCE_DIR}/sw/sdk/hal_exports.list)
target_include_directories(stereovp PRIVATE ${PROJECT_SOURCE_DIR}/sw/sdk)
target_link_libraries(stereovp PRIVATE ${CMAKE_DL_LIBS})
target_link_options(stereovp PRIVATE "LINKER:--dynamic-list=${STEREOVP_HAL_EXPORTS}")
set_property(TARGET stereovp APPEND PROPERTY LINK_DEPENDS ${STEREOVP_HAL_EXPORTS})
