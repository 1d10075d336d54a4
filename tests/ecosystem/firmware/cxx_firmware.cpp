// A firmware written in C++ against the same SDK header: the entry point, the ABI version and
// the checks link as they do from C.
#include <stereovp/firmware.h>

#include <array>

int stereovp_firmware_main(void) {
  FW_REQUIRE(board_check_id() == 0, "not a stereovp board");
  std::array<uint32_t, 2> frames{};
  FW_CHECK(board_frames(&frames[0]) == 0 && frames[0] > 0, "BOARD.FRAMES unreadable or 0");
  hal_log(HAL_LOG_INFO, "cxx_firmware: BOARD.FRAMES = %u", frames[0]);
  return FW_RESULT();
}
