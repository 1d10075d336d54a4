# The CI subset of the asan build (docs/testing.md, "The asan stage"): the test programs below,
# chosen by their measured time under ASan + UBSan: the model-level programs, every SystemC model
# program, and the `stereovp run` programs on the model core (test_run, test_monitor). They get
# the label asan_ci there, and the target asan_ci builds only them. The rest of the suite under
# ASan is `scripts/test_sanitizers.sh asan`.
set(STEREOVP_ASAN_CI_TESTS
  test_fifo_model test_memctrl_unit test_memctrl_equiv test_i2c test_fault_plan test_trace
  test_golden_matcher test_golden_accuracy test_golden_evaluator test_golden_scene test_golden_camera_gray
  test_golden_image_writer test_vga_timing test_vga_scanout test_camera_d5m test_board_config test_contention
  test_pu_model_alone
  fuzz_replay_config fuzz_replay_d5m_i2c fuzz_replay_image_source fuzz_replay_sweep_spec
  # SystemC
  test_bus test_ssram test_board_regs test_copy_engine test_memctrl_regs test_pu_module test_pu_regs
  test_i2c_regs test_firmware_runner test_board_control test_memctrl_tlm test_vga_regs test_camif_regs
  test_vga_module test_vga_tlm test_firmware_watchdog
  # stereovp run
  test_run test_monitor)
if(STEREOVP_SANITIZE AND NOT TARGET asan_ci)  # (this file is included twice)
  add_custom_target(asan_ci)
endif()

# Appends asan_ci to the label list variable `labels_var` (and makes the target asan_ci build
# `target`) when `target` is one of the asan build's CI subset.
function(stereovp_asan_ci_labels labels_var target)
  if(STEREOVP_SANITIZE AND target IN_LIST STEREOVP_ASAN_CI_TESTS)
    add_dependencies(asan_ci ${target})
    set(${labels_var} ${${labels_var}} asan_ci PARENT_SCOPE)
  endif()
endfunction()

# stereovp_add_test(<name> SOURCES <files...> [LIBS <targets...>] [SYSTEMC] [LABELS <labels...>]
#                   [TIMEOUT <seconds>])
#
# One executable per test file. Plain tests link gtest_main and register each TEST through
# gtest_discover_tests. SYSTEMC tests link GTest::gtest (never gtest_main: libsystemc.so defines
# main(), and with gtest_main after it the binary would run no test and exit 0) plus
# tests/support/sc_gtest_main.cpp, whose sc_main calls RUN_ALL_TESTS(); SystemC elaborates once
# per process, so such a file is one CTest case.
#
# In the asan build (STEREOVP_SANITIZE) a test program of STEREOVP_ASAN_CI_TESTS also gets the
# label asan_ci (the part of the suite CI runs under ASan + UBSan).
function(stereovp_add_test name)
  cmake_parse_arguments(T "SYSTEMC" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  stereovp_asan_ci_labels(T_LABELS ${name})
  if(T_SYSTEMC)
    add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/sc_gtest_main.cpp)
    target_link_libraries(${name} PRIVATE ${T_LIBS} stereovp_systemc GTest::gtest)
  else()
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(${name} PRIVATE ${STEREOVP_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    STEREOVP_SHARED_DATA="${STEREOVP_SHARED_DATA}"
    STEREOVP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    STEREOVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(T_SYSTEMC)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
      ENVIRONMENT "SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1" LABELS "${T_LABELS};systemc")
  else()
    # One LABELS pair per label: gtest_discover_tests flattens PROPERTIES into name/value pairs, so
    # a list value would keep only its first element (CMake issue 17812); CTest appends each pair.
    set(label_properties "")
    foreach(label IN LISTS T_LABELS)
      list(APPEND label_properties LABELS ${label})
    endforeach()
    # NO_PRETTY_VALUES: a value-parameterised test is named by its instantiation's name generator
    # only (every INSTANTIATE_TEST_SUITE_P has one). Otherwise CMake 3.25 keeps gtest's
    # "# GetParam() = <bytes>" comment in the name of each test whose suffix is not a number, and
    # bytes of pointers make the names, and so CTest's timing data, differ from build to build.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
      PROPERTIES TIMEOUT ${T_TIMEOUT} ${label_properties})
  endif()
endfunction()
