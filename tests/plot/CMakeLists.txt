# scripts/plot_run.py (docs/plots.md): the plots of a hand-made trace, of real runs with --trace and
# of a contention --find-min-clock search; their numbers against stats.json; bad input.
add_test(NAME plot_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.py $<TARGET_FILE:stereovp> ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_run PROPERTIES LABELS "plot" TIMEOUT 900)
