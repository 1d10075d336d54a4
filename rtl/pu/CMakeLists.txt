# The disparity processing unit: one Verilated library per architecture of the thesis (Table 4.1).
#   stereovp_pu_arch<N>  ->  class Vpu_arch<N> (header Vpu_arch<N>.h), top module pu_arch with ARCH = N
# Single-threaded, Verilated with VCD trace support: `--vcd-rtl` opens a VerilatedVcdC at run time
# (docs/rtl.md, "RTL waveform"); with no trace open the model's cost is unchanged within 1 %.

set(STEREOVP_PU_RTL
  ${CMAKE_CURRENT_SOURCE_DIR}/pu_arch.v
  ${CMAKE_CURRENT_SOURCE_DIR}/stereo_pu.v
  ${CMAKE_CURRENT_SOURCE_DIR}/pu_linebuf.v
  ${CMAKE_CURRENT_SOURCE_DIR}/pu_cmp_node.v
)
set(STEREOVP_PU_RTL ${STEREOVP_PU_RTL} PARENT_SCOPE)

add_library(stereovp_pu_verilated INTERFACE)
foreach(arch 1 2 3 4 5)
  set(lib stereovp_pu_arch${arch})
  add_library(${lib} STATIC)
  verilate(${lib}
    SOURCES ${STEREOVP_PU_RTL}
    TOP_MODULE pu_arch
    PREFIX Vpu_arch${arch}
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Vpu_arch${arch}
    TRACE
    VERILATOR_ARGS -GARCH=${arch} -O3 --x-assign fast --x-initial fast -Wall -Wno-fatal
    OPT_FAST -O3
    OPT_SLOW -O1
  )
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(stereovp_pu_verilated INTERFACE ${lib})
endforeach()
