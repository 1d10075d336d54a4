cmake_minimum_required(VERSION 3.22)
project(stereovp VERSION 0.1.0 LANGUAGES C CXX)

# libsystemc-dev was built as C++17: any other standard fails at link time with
# an undefined sc_api_version_2_3_4_cxx2017xxL symbol.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(STEREOVP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(STEREOVP_SANITIZE)
  # No recovery: a UBSan report fails the test that hit it instead of scrolling past. The asan
  # preset configures Release, so that the Verilated libraries compile exactly as in build/ and come
  # from ccache (cmake/Sanitizers.cmake takes these options off them again); -O2 -g gives the code
  # under test RelWithDebInfo's optimisation and the line numbers of its reports.
  set(STEREOVP_SANITIZE_OPTIONS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -O2 -g)
  add_compile_options(${STEREOVP_SANITIZE_OPTIONS})
  add_link_options(-fsanitize=address,undefined)
endif()
option(STEREOVP_TSAN "Build with ThreadSanitizer (the tsan preset: the PNG writer thread's tests)" OFF)
if(STEREOVP_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# libFuzzer targets (tests/fuzz, the fuzz preset, clang): every library they link is instrumented
# for coverage and checked by ASan + UBSan; the targets themselves link -fsanitize=fuzzer.
option(STEREOVP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(STEREOVP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to the project's own code only (Verilator's generated code has its own flags).
set(STEREOVP_WARNINGS -Wall -Wextra)

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/StereovpTest.cmake)

enable_testing()
include(GoogleTest)

# Shared data (Middlebury pairs) lives beside the project; tests that need it are told where.
set(STEREOVP_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Directory holding middlebury/<set>/ (read-only test data, never committed)")

# Build-tree files the install rules take (cmake/Install.cmake): the staged SDK headers
# (sw/sdk) and the generated bash completion (platform).
set(STEREOVP_SDK_INCLUDE_DIR ${CMAKE_BINARY_DIR}/sdk/include)
set(STEREOVP_BASH_COMPLETION ${CMAKE_BINARY_DIR}/share/bash-completion/completions/stereovp)

# The block diagram, in build order: golden reference first, then RTL, the TLM models,
# the board top and CLI, then tests and benchmarks.
add_subdirectory(models/time)
add_subdirectory(models/trace)
add_subdirectory(models/golden)
add_subdirectory(models/camera)
add_subdirectory(models/i2c)
add_subdirectory(rtl)
add_subdirectory(models/fifo)
add_subdirectory(models/vga)
add_subdirectory(models/sram)
add_subdirectory(models/memctrl)
add_subdirectory(models/traffic)
add_subdirectory(models/pu)
add_subdirectory(models/faults)
add_subdirectory(models/bus)
add_subdirectory(models/irq)
add_subdirectory(models/board)
add_subdirectory(models/cpu)
add_subdirectory(sw)
add_subdirectory(platform)
add_subdirectory(tests)
add_subdirectory(bench)
include(cmake/Install.cmake)
if(STEREOVP_SANITIZE)
  include(cmake/Sanitizers.cmake)
  stereovp_sanitize_skip_verilated(${PROJECT_SOURCE_DIR})
endif()
