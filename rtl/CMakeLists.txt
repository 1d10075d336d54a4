# Synthesizable Verilog, Verilated for the platform and the co-verification tests.
add_subdirectory(pu)
add_subdirectory(fifo)
add_subdirectory(camif)
add_subdirectory(board)
