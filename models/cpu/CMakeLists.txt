# The CPU side: the firmware runner (host-compiled firmware in an SC_THREAD on the MMIO bus).
add_library(stereovp_cpu STATIC firmware_runner.cpp firmware_guard.cpp)
target_include_directories(stereovp_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_cpu PUBLIC stereovp_irq)
target_compile_options(stereovp_cpu PRIVATE ${STEREOVP_WARNINGS})
