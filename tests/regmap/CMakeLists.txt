# The register map's generation (scripts/regmap/generate.sh; needs the .venv scripts/setup.sh makes):
# the committed views are current, and bad descriptions stop it with the compiler's message.
foreach(mode current refuses)
  add_test(NAME regmap_${mode} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_regmap.py ${PROJECT_SOURCE_DIR} ${mode})
  set_tests_properties(regmap_${mode} PROPERTIES LABELS "firmware;regmap" TIMEOUT 300)
endforeach()
# The firmware against the bare-metal HAL back end compiles freestanding, each file on its own
# into the test's own directory (independent of the build tree's objects).
get_target_property(_bm_sources stereovp_fw_baremetal SOURCES)
list(TRANSFORM _bm_sources PREPEND ${PROJECT_SOURCE_DIR}/sw/)
add_test(NAME firmware_baremetal_compiles COMMAND ${CMAKE_COMMAND}
  -DCC=${CMAKE_C_COMPILER} "-DSOURCES=${_bm_sources}"
  "-DINCLUDES=${PROJECT_SOURCE_DIR}/sw/hal;${PROJECT_SOURCE_DIR}/sw/drivers;${PROJECT_SOURCE_DIR}/sw/scenarios/common;${PROJECT_SOURCE_DIR}/platform/generated"
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/baremetal -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_baremetal.cmake)
set_tests_properties(firmware_baremetal_compiles PROPERTIES LABELS "firmware" TIMEOUT 300)
