# The D5M camera interface (thesis §3.1.1), Verilated alone for the equivalence test against the
# camera model (tests/rtl/camif_equiv_test.cpp):
#   stereovp_rtl_camif -> class Vcamif (MAX_PIXELS = 1024, the PU's run-time line limit)
add_library(stereovp_rtl_camif STATIC)
verilate(stereovp_rtl_camif
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/camif.v
  TOP_MODULE camif
  PREFIX Vcamif
  DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Vcamif
  VERILATOR_ARGS -O3 -Wall
  OPT_FAST -O2)
set_target_properties(stereovp_rtl_camif PROPERTIES POSITION_INDEPENDENT_CODE ON)
