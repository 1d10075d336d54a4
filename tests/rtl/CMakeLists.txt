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

# The controller RTL against the C++ controller's cycle-stepped reference: one Verilated test top
# (the controller with its eight FIFOs) per FIFO depth (ASIZE 3..6) and read stop (0 look-ahead,
# 1 wfull), class Vmemctrl_equiv_a<ASIZE>_s<READ_STOP>.
set(STEREOVP_MEMCTRL_EQUIV_RTL
  ${CMAKE_CURRENT_SOURCE_DIR}/memctrl_equiv_top.v
  ${PROJECT_SOURCE_DIR}/rtl/memctrl/memctrl.v
  ${PROJECT_SOURCE_DIR}/rtl/memctrl/memctrl_addrgen.v
  ${PROJECT_SOURCE_DIR}/rtl/memctrl/memctrl_fifo.v
  ${PROJECT_SOURCE_DIR}/rtl/fifo/fifomem.v
  ${PROJECT_SOURCE_DIR}/rtl/fifo/sync_r2w.v
  ${PROJECT_SOURCE_DIR}/rtl/fifo/sync_w2r.v
  ${PROJECT_SOURCE_DIR}/rtl/fifo/rptr_empty.v
  ${PROJECT_SOURCE_DIR}/rtl/fifo/wptr_full.v)
set(_memctrl_equiv_libs)
foreach(asize 3 4 5 6)
  foreach(stop 0 1)
    set(prefix Vmemctrl_equiv_a${asize}_s${stop})
    set(lib stereovp_rtl_memctrl_equiv_a${asize}_s${stop})
    add_library(${lib} STATIC)
    verilate(${lib}
      SOURCES ${STEREOVP_MEMCTRL_EQUIV_RTL}
      TOP_MODULE memctrl_equiv_top
      PREFIX ${prefix}
      DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${prefix}
      VERILATOR_ARGS -O3 -Wall -GASIZE=${asize} -GREAD_STOP=${stop}
      OPT_FAST -O2)
    target_link_libraries(${lib} PUBLIC Threads::Threads)
    list(APPEND _memctrl_equiv_libs ${lib})
  endforeach()
endforeach()
stereovp_add_test(test_memctrl_rtl
  SOURCES test_memctrl_rtl.cpp
  LIBS ${_memctrl_equiv_libs} stereovp_memctrl stereovp_traffic stereovp_sram_pins
  LABELS rtl memctrl
  TIMEOUT 900)
# verilated.h trips -Wextra (unused parameter); our own code keeps the warnings.
target_compile_options(test_memctrl_rtl PRIVATE -Wno-unused-parameter)

# The controller's RTL register block on its bus (class Vmemctrl_regs, ASIZE 5).
add_library(stereovp_rtl_memctrl_regs STATIC)
verilate(stereovp_rtl_memctrl_regs
  SOURCES ${PROJECT_SOURCE_DIR}/rtl/memctrl/memctrl_regs.v
  TOP_MODULE memctrl_regs
  PREFIX Vmemctrl_regs
  DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Vmemctrl_regs
  VERILATOR_ARGS -O3 -Wall -GASIZE=5
  OPT_FAST -O1)
target_link_libraries(stereovp_rtl_memctrl_regs PUBLIC Threads::Threads)
stereovp_add_test(test_memctrl_regs_rtl
  SOURCES test_memctrl_regs_rtl.cpp
  LIBS stereovp_rtl_memctrl_regs
  LABELS rtl memctrl)
target_compile_options(test_memctrl_regs_rtl PRIVATE -Wno-unused-parameter)

# The pin-level SSRAM model the controller harness (and the whole-board run) drive.
stereovp_add_test(test_memctrl_ssram
  SOURCES test_memctrl_ssram.cpp
  LIBS stereovp_sram_pins
  LABELS rtl memctrl sram)
