# stereovp sweep (docs/sweeps.md): the CLI, the metric vocabulary against real outputs, and a
# sweep through a real single-node Slurm cluster (label slurm; needs root, munge and slurm-wlm).
stereovp_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS nlohmann_json::nlohmann_json
  LABELS sweep cli TIMEOUT 600)
add_dependencies(test_sweep_cli stereovp)
stereovp_add_test(test_sweep_metrics SOURCES test_sweep_metrics.cpp ${PROJECT_SOURCE_DIR}/platform/cmd_sweep_metrics.cpp
  LIBS stereovp_golden nlohmann_json::nlohmann_json LABELS sweep TIMEOUT 600)
target_include_directories(test_sweep_metrics PRIVATE ${PROJECT_SOURCE_DIR}/platform)
add_dependencies(test_sweep_metrics stereovp)
add_test(NAME slurm_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:stereovp>
          ${CMAKE_CURRENT_SOURCE_DIR}/small_contention.json)
set_tests_properties(slurm_sweep PROPERTIES LABELS "slurm;sweep" TIMEOUT 180)
