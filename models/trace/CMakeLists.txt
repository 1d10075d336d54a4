# The trace seam (probe.h, header only): the hooks the memory models call while a trace is written.
add_library(stereovp_trace_probe INTERFACE)
target_include_directories(stereovp_trace_probe INTERFACE ${PROJECT_SOURCE_DIR}/models)
target_link_libraries(stereovp_trace_probe INTERFACE stereovp_time)

# The recorder behind the probes and the two writers (Perfetto JSON timeline, VCD); plain C++.
add_library(stereovp_trace STATIC recorder.cpp options.cpp sink.cpp timeline.cpp vcd.cpp)
target_link_libraries(stereovp_trace PUBLIC stereovp_trace_probe nlohmann_json::nlohmann_json PRIVATE stereovp_outputs ZLIB::ZLIB)
target_include_directories(stereovp_trace PRIVATE ${PROJECT_SOURCE_DIR}/models)
target_compile_options(stereovp_trace PRIVATE ${STEREOVP_WARNINGS})
