# Programs that print figures (not tests): run them from build/bin.
add_executable(bench_golden bench_golden.cpp)
target_link_libraries(bench_golden PRIVATE stereovp_golden ${OpenCV_LIBS})
target_compile_options(bench_golden PRIVATE ${STEREOVP_WARNINGS})

add_executable(bench_rtl bench_rtl.cpp)
target_link_libraries(bench_rtl PRIVATE stereovp_pu_rtl stereovp_golden ${OpenCV_LIBS})
target_compile_options(bench_rtl PRIVATE ${STEREOVP_WARNINGS})

add_executable(bench_stream bench_stream.cpp)
target_link_libraries(bench_stream PRIVATE stereovp_golden ${OpenCV_LIBS})
target_compile_options(bench_stream PRIVATE ${STEREOVP_WARNINGS})
