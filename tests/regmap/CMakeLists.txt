# The register map's single source: generator checks and the committed document.
add_test(NAME regmap_generator COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_gen_regmap.py ${PROJECT_SOURCE_DIR})
set_tests_properties(regmap_generator PROPERTIES LABELS "firmware" TIMEOUT 60)
# The firmware against the bare-metal HAL back end compiles freestanding, each file on its own
# into the test's own directory (independent of the build tree's objects).
get_target_property(_bm_sources stereovp_fw_baremetal SOURCES)
list(TRANSFORM _bm_sources PREPEND ${PROJECT_SOURCE_DIR}/sw/)
add_test(NAME firmware_baremetal_compiles COMMAND ${CMAKE_COMMAND}
  -DCC=${CMAKE_C_COMPILER} "-DSOURCES=${_bm_sources}"
  "-DINCLUDES=${PROJECT_SOURCE_DIR}/sw/hal;${PROJECT_SOURCE_DIR}/sw/drivers;${PROJECT_SOURCE_DIR}/sw/scenarios/common;${CMAKE_BINARY_DIR}/generated"
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/baremetal -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_baremetal.cmake)
set_tests_properties(firmware_baremetal_compiles PROPERTIES LABELS "firmware" TIMEOUT 300)
