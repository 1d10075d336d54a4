# The board top, its configuration and the stereovp CLI.
add_executable(stereovp
  main.cpp
  cmd_scene.cpp
  cmd_match.cpp
  cmd_contention.cpp
  cmd_run.cpp
)
# The configuration as types (no SystemC): the CLI's resolution, the checks, the SRAM layout.
add_library(stereovp_board_config STATIC config.cpp board_config.cpp)
target_include_directories(stereovp_board_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereovp_board_config PUBLIC stereovp_memctrl stereovp_vga nlohmann_json::nlohmann_json)
target_compile_options(stereovp_board_config PRIVATE ${STEREOVP_WARNINGS})
# The board: the De2_70 module, its two controls, the firmware side, the run and its report.
add_library(stereovp_board STATIC
  board.cpp
  board_report.cpp
  board_firmware.cpp
  de2_70.cpp
  direct_control.cpp
  firmware_control.cpp
  logging.cpp
)
target_include_directories(stereovp_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(stereovp_board PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp_board PUBLIC stereovp_board_config stereovp_golden nlohmann_json::nlohmann_json
  stereovp_camera_sc stereovp_memctrl_tlm stereovp_sram stereovp_vga_sc stereovp_pu_sc stereovp_systemc
  stereovp_firmware stereovp_i2c)
# The register blocks of the firmware side, each in its block's room.
target_link_libraries(stereovp_board PUBLIC stereovp_board_regs stereovp_camif_regs stereovp_i2c_regs
  stereovp_memctrl_regs stereovp_pu_regs stereovp_vga_regs stereovp_copy_engine)
target_link_libraries(stereovp PRIVATE stereovp_board stereovp_board_config)
target_link_libraries(stereovp PRIVATE stereovp_golden CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(stereovp PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp PRIVATE stereovp_traffic)  # contention study (issue 4)
target_link_libraries(stereovp PRIVATE stereovp_pu_rtl)  # match --impl rtl (issue 3)
target_link_libraries(stereovp PRIVATE stereovp_camera_sc stereovp_memctrl_tlm stereovp_sram stereovp_vga_sc
  stereovp_pu_sc stereovp_systemc)  # the board (issue 5)
target_link_libraries(stereovp PRIVATE stereovp_firmware stereovp_i2c)  # firmware on the board (issue 6)
