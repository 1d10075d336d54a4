# The trace seam (probe.h, header only): the hooks the memory models call while a trace is written.
add_library(stereovp_trace_probe INTERFACE)
target_include_directories(stereovp_trace_probe INTERFACE ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_trace_probe INTERFACE stereovp_time)
