# How every output file appears (temporary name + rename, staged per command): no SystemC, no OpenCV.
add_library(stereovp_outputs STATIC output_files.cpp)
target_include_directories(stereovp_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(stereovp_outputs PRIVATE ${STEREOVP_WARNINGS})

# The golden reference (no SystemC): matcher, camera gray, evaluator, synthetic scene, image I/O.
add_library(stereovp_golden STATIC
  arch.cpp
  camera_gray.cpp
  image_io.cpp
  image_writer.cpp
  evaluator.cpp
  matcher.cpp
  pixel_stream_matcher.cpp
  scene.cpp
  sad_kernel_generic.cpp
  sad_kernel_avx2.cpp
  sad_kernel_avx512.cpp
  stream_kernel_generic.cpp
  stream_kernel_avx2.cpp
  stream_kernel_avx512.cpp
)
target_include_directories(stereovp_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_golden PUBLIC stereovp_outputs ${OpenCV_LIBS} Threads::Threads)
target_include_directories(stereovp_golden SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(stereovp_golden PRIVATE ${STEREOVP_WARNINGS})
# One copy of the inner loops per instruction set (sad_kernel.inc for SadMatcher, stream_kernel.inc
# for PixelStreamMatcher); the matchers dispatch at run time, so the binary still runs on a CPU
# without AVX.
set_source_files_properties(sad_kernel_generic.cpp sad_kernel_avx2.cpp sad_kernel_avx512.cpp
  stream_kernel_generic.cpp stream_kernel_avx2.cpp stream_kernel_avx512.cpp
  PROPERTIES COMPILE_OPTIONS "-O3")
set_property(SOURCE sad_kernel_avx2.cpp stream_kernel_avx2.cpp APPEND PROPERTY COMPILE_OPTIONS -mavx2)
set_property(SOURCE sad_kernel_avx512.cpp stream_kernel_avx512.cpp APPEND PROPERTY COMPILE_OPTIONS
  -mavx512f -mavx512bw -mavx512vl -mprefer-vector-width=512)
