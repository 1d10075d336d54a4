# Synthesizable Verilog, Verilated for the platform and the co-verification tests.
add_subdirectory(fifo)
