include(${PROJECT_SOURCE_DIR}/cmake/StereovpTest.cmake)
# Mirrors models/ and rtl/.
add_subdirectory(golden)
add_subdirectory(cli)
add_subdirectory(rtl)
add_subdirectory(fifo)
add_subdirectory(sram)
add_subdirectory(memctrl)
add_subdirectory(contention)
