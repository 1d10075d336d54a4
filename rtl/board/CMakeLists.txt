# The whole DE2-70 top, Verilated for `stereovp run --board rtl` (platform/board_rtl.cpp), with
# STEREOVP_SIM_CLOCKS: the harness drives the PLL's outputs and the run's geometry.
#   stereovp_board_rtl_arch<N> -> class Vde2_70_top_arch<N> (de2_70_top with ARCH = N)
# STEREOVP_BOARD_RTL_ARCHS lists the architectures built (each is a few minutes of compile);
# `--board rtl --arch N` for another one stops with an error.
set(STEREOVP_BOARD_RTL_ARCHS "2;5" CACHE STRING "Architectures of the Verilated DE2-70 top (stereovp run --board rtl)")
execute_process(COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sources.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _board_src OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(_board_src UNIX_COMMAND "${_board_src}")
list(TRANSFORM _board_src PREPEND ${PROJECT_SOURCE_DIR}/)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/de2_70/de2_70.qsf)

add_library(stereovp_board_rtl_verilated INTERFACE)
foreach(arch ${STEREOVP_BOARD_RTL_ARCHS})
  set(lib stereovp_board_rtl_arch${arch})
  add_library(${lib} STATIC)
  verilate(${lib}
    SOURCES ${_board_src}
    TOP_MODULE de2_70_top
    PREFIX Vde2_70_top_arch${arch}
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Vde2_70_top_arch${arch}
    VERILATOR_ARGS -GARCH=${arch} -GLINE_WIDTH=1024 -DSTEREOVP_SIM_CLOCKS -O3 --x-assign fast --x-initial fast
      -Wall -Wno-fatal
    OPT_FAST -O2
    OPT_SLOW -O1)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(stereovp_board_rtl_verilated INTERFACE ${lib})
  target_compile_definitions(stereovp_board_rtl_verilated INTERFACE STEREOVP_BOARD_RTL_ARCH${arch}=1)
endforeach()
