# Cummings-style async FIFO (twin of models/fifo): Verilated for the co-simulation test.
#   stereovp_rtl_fifo -> class Vasync_fifo (DSIZE=32, ASIZE=5, the thesis' 32 x 32)
#   stereovp_rtl_fifo_a3 -> class Vasync_fifo_a3 (DSIZE=32, ASIZE=3: 8 words, flags toggle often)
set(STEREOVP_FIFO_RTL
  ${CMAKE_CURRENT_SOURCE_DIR}/async_fifo.v
  ${CMAKE_CURRENT_SOURCE_DIR}/fifomem.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sync_r2w.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sync_w2r.v
  ${CMAKE_CURRENT_SOURCE_DIR}/rptr_empty.v
  ${CMAKE_CURRENT_SOURCE_DIR}/wptr_full.v
)
function(stereovp_verilate_fifo lib prefix asize)
  add_library(${lib} STATIC)
  verilate(${lib}
    SOURCES ${STEREOVP_FIFO_RTL}
    TOP_MODULE async_fifo
    PREFIX ${prefix}
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${prefix}
    VERILATOR_ARGS -O3 -Wall -GASIZE=${asize} -GDSIZE=32
    OPT_FAST -O2)
  target_link_libraries(${lib} PUBLIC Threads::Threads)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
stereovp_verilate_fifo(stereovp_rtl_fifo Vasync_fifo 5)
stereovp_verilate_fifo(stereovp_rtl_fifo_a3 Vasync_fifo_a3 3)
