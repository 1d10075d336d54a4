# Interrupt controller (register-map block "irq").
add_library(stereovp_irq STATIC irq_controller.cpp)
target_include_directories(stereovp_irq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_irq PUBLIC stereovp_bus stereovp_trace_probe)
target_compile_options(stereovp_irq PRIVATE ${STEREOVP_WARNINGS})
