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
  logging.cpp
)
target_link_libraries(stereovp PRIVATE stereovp_golden CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(stereovp PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp PRIVATE stereovp_traffic)  # contention study (issue 4)
target_link_libraries(stereovp PRIVATE stereovp_pu_rtl)  # match --impl rtl (issue 3)
target_link_libraries(stereovp PRIVATE stereovp_camera_sc stereovp_memctrl_tlm stereovp_sram stereovp_vga_sc
  stereovp_pu_sc stereovp_systemc)  # the board (issue 5)
target_link_libraries(stereovp PRIVATE stereovp_firmware stereovp_i2c)  # firmware on the board (issue 6)
# The register blocks of the firmware side, each in its block's room.
target_link_libraries(stereovp PRIVATE stereovp_board_regs stereovp_camif_regs stereovp_i2c_regs stereovp_memctrl_regs
  stereovp_pu_regs stereovp_vga_regs stereovp_copy_engine)
