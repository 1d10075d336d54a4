# Programs that print figures (not tests): run them from build/bin.
add_executable(bench_golden bench_golden.cpp)
target_link_libraries(bench_golden PRIVATE stereovp_golden ${OpenCV_LIBS})
target_compile_options(bench_golden PRIVATE ${STEREOVP_WARNINGS})
