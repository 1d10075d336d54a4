# An out-of-tree firmware for the stereovp virtual board: built against the installed SDK,
# run by the installed platform. From an empty folder (docs/firmware.md, "Your own firmware"):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<stereovp prefix, e.g. /usr>
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.22)
project(myfw VERSION 1.0 LANGUAGES C)

find_package(stereovp 0.1 CONFIG REQUIRED)

# libmyfw.so: one C file, linked to stereovp::firmware (drivers, boot and streaming helpers).
stereovp_add_firmware(myfw myfw.c)

# The firmware on the platform: two frames on the built-in scene. Exit status 0: the firmware
# returned 0 and no data was lost (4: data lost, 5: the firmware failed or crashed).
enable_testing()
add_test(NAME myfw_streams_two_frames
         COMMAND stereovp::stereovp run --firmware $<TARGET_FILE:myfw> --frames 2
                 --set log.modules.firmware=info --out ${CMAKE_CURRENT_BINARY_DIR}/out)
