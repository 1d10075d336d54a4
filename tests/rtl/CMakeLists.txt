# Co-verification of the Verilated PU against the golden matcher (no SystemC).
stereovp_add_test(test_pu_rtl
  SOURCES test_pu_rtl.cpp
  LIBS stereovp_pu_rtl stereovp_golden
  LABELS rtl
  TIMEOUT 300)

stereovp_add_test(test_cli_rtl
  SOURCES test_cli_rtl.cpp
  LIBS stereovp_pu_rtl
  LABELS rtl cli
  TIMEOUT 300)
add_dependencies(test_cli_rtl stereovp)

# The camera interface RTL against the camera model (no SystemC).
stereovp_add_test(test_camif_rtl
  SOURCES camif_equiv_test.cpp
  LIBS stereovp_rtl_camif stereovp_camera
  LABELS rtl camera
  TIMEOUT 300)

# The VGA controller RTL behind the async FIFO RTL (vga_tb.v) against the VGA model:
#   stereovp_rtl_vga_tb_a5_d64 -> Vvga_tb_a5_d64 (32 words, D = 64), _a3_d32 (8 words, D = 32)
function(stereovp_verilate_vga_tb asize d)
  set(prefix Vvga_tb_a${asize}_d${d})
  add_library(stereovp_rtl_vga_tb_a${asize}_d${d} STATIC)
  verilate(stereovp_rtl_vga_tb_a${asize}_d${d}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/vga_tb.v ${PROJECT_SOURCE_DIR}/rtl/vga/vga_ctrl.v ${STEREOVP_FIFO_RTL_FILES}
    TOP_MODULE vga_tb
    PREFIX ${prefix}
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${prefix}
    VERILATOR_ARGS -O3 -Wall -GASIZE=${asize} -GNUM_DISPARITIES=${d}
    OPT_FAST -O2)
endfunction()
set(STEREOVP_FIFO_RTL_FILES)
foreach(f async_fifo fifomem sync_r2w sync_w2r rptr_empty wptr_full)
  list(APPEND STEREOVP_FIFO_RTL_FILES ${PROJECT_SOURCE_DIR}/rtl/fifo/${f}.v)
endforeach()
stereovp_verilate_vga_tb(5 64)
stereovp_verilate_vga_tb(3 32)
stereovp_add_test(test_vga_rtl
  SOURCES vga_equiv_test.cpp
  LIBS stereovp_rtl_vga_tb_a5_d64 stereovp_rtl_vga_tb_a3_d32 stereovp_vga
  LABELS rtl vga
  TIMEOUT 600)

# The DE2-70 top's Quartus settings against its port list (every port bit one pin, every assigned
# name a port, no location twice), and each rule shown to catch a broken .qsf.
add_test(NAME board_pins COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/board_pins_check.py --self-test ${PROJECT_SOURCE_DIR})
set_tests_properties(board_pins PROPERTIES LABELS "rtl;board" TIMEOUT 120)
