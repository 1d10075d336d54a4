# The ecosystem around the platform: firmware shared objects run with `stereovp run --firmware
# PATH` (label "firmware"; built here against the SDK exactly as an out-of-tree firmware is), the
# CLI a user meets (label "cli": help, version, completion, a run repeated from its config.json),
# and -- label "package" -- installing, the out-of-tree example against the installed SDK and the
# Debian package.

# A firmware shared object built against the SDK target, as examples/firmware builds one
# against the installed stereovp::firmware.
set(STEREOVP_TEST_FIRMWARE_DIR ${CMAKE_BINARY_DIR}/tests/firmware_so)
function(stereovp_test_firmware name)
  cmake_parse_arguments(F "" "" "SOURCES;DEFINES" ${ARGN})
  add_library(${name} MODULE ${F_SOURCES})
  target_link_libraries(${name} PRIVATE stereovp::firmware)
  target_compile_definitions(${name} PRIVATE ${F_DEFINES})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${STEREOVP_TEST_FIRMWARE_DIR}
    C_STANDARD 11 C_EXTENSIONS OFF)
  add_dependencies(test_firmware_so ${name})
endfunction()

stereovp_add_test(test_firmware_so SOURCES test_firmware_so.cpp LIBS nlohmann_json::nlohmann_json
  LABELS firmware TIMEOUT 900)
target_compile_definitions(test_firmware_so PRIVATE STEREOVP_TEST_FIRMWARE_DIR="${STEREOVP_TEST_FIRMWARE_DIR}")
add_dependencies(test_firmware_so stereovp)
# The in-tree scenario's file as is: it includes the drivers' headers by their flat names.
stereovp_test_firmware(fw_boot_capture SOURCES firmware/boot_capture_so.c
  ${PROJECT_SOURCE_DIR}/sw/scenarios/boot_capture/boot_capture.c)
target_include_directories(fw_boot_capture PRIVATE ${STEREOVP_SDK_INCLUDE_DIR}/stereovp)
stereovp_test_firmware(fw_vga_on_pu_output SOURCES firmware/vga_on_pu_output.c)
target_include_directories(fw_vga_on_pu_output PRIVATE ${STEREOVP_SDK_INCLUDE_DIR}/stereovp)
stereovp_test_firmware(fw_crash_null SOURCES firmware/crash.c DEFINES CRASH_NULL)
stereovp_test_firmware(fw_crash_div SOURCES firmware/crash.c DEFINES CRASH_DIV)
stereovp_test_firmware(fw_crash_stack SOURCES firmware/crash.c DEFINES CRASH_STACK)
# Their faults are the tests' input: in the asan build they stay uninstrumented, so that they fault
# as a firmware does (caught by models/cpu/firmware_guard.cpp), not in an ASan or UBSan check.
if(STEREOVP_SANITIZE)
  foreach(fw fw_crash_null fw_crash_div fw_crash_stack)
    target_compile_options(${fw} PRIVATE -fno-sanitize=all)
  endforeach()
endif()
stereovp_test_firmware(fw_returns_3 SOURCES firmware/returns_3.c)
stereovp_test_firmware(fw_no_entry SOURCES firmware/no_entry.c)
stereovp_test_firmware(fw_wrong_abi SOURCES firmware/wrong_abi.c)
stereovp_test_firmware(fw_no_abi SOURCES firmware/no_abi.c)
stereovp_test_firmware(fw_missing_symbol SOURCES firmware/missing_symbol.c)
stereovp_test_firmware(fw_cxx SOURCES firmware/cxx_firmware.cpp)
set_target_properties(fw_cxx PROPERTIES CXX_STANDARD 17)

stereovp_add_test(test_cli_product SOURCES test_cli_product.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(test_cli_product stereovp stereovp_bash_completion)

# Label "package": install into a prefix inside the build tree, build and run the out-of-tree
# example against it, build the Debian package and check it holds what the install holds.
set(_pkg ${CMAKE_CURRENT_SOURCE_DIR}/package.sh)
set(_prefix ${CMAKE_BINARY_DIR}/tests/package/prefix)
add_test(NAME package_install COMMAND bash ${_pkg} install ${CMAKE_BINARY_DIR} ${_prefix})
add_test(NAME package_example COMMAND bash ${_pkg} example ${CMAKE_BINARY_DIR} ${_prefix}
         ${PROJECT_SOURCE_DIR}/examples/firmware ${CMAKE_BINARY_DIR}/tests/package/example)
add_test(NAME package_deb COMMAND bash ${_pkg} deb ${CMAKE_BINARY_DIR} ${_prefix} ${CMAKE_BINARY_DIR}/tests/package/deb)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP stereovp_prefix LABELS package)
set_tests_properties(package_example package_deb PROPERTIES FIXTURES_REQUIRED stereovp_prefix
  LABELS package TIMEOUT 300)
