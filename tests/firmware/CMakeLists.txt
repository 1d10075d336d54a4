# Firmware scenarios on the board (stereovp run --firmware NAME), label "firmware".
stereovp_add_test(test_firmware SOURCES test_firmware.cpp LIBS stereovp_golden nlohmann_json::nlohmann_json
  LABELS firmware TIMEOUT 900)
add_dependencies(test_firmware stereovp)
