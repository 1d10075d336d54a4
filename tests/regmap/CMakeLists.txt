# The register map's single source: generator checks and the committed document.
add_test(NAME regmap_generator COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_gen_regmap.py ${PROJECT_SOURCE_DIR})
set_tests_properties(regmap_generator PROPERTIES LABELS "firmware" TIMEOUT 60)
# The firmware against the bare-metal HAL back end compiles (built with ALL; this re-checks it).
add_test(NAME firmware_baremetal_compiles COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target stereovp_fw_baremetal)
set_tests_properties(firmware_baremetal_compiles PROPERTIES LABELS "firmware" TIMEOUT 300)
