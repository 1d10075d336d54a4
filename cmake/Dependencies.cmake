# Every external dependency, found the way its users find it.

# SystemC 2.3.4 from Debian ships only a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc>=2.3.3)
add_library(stereovp_systemc INTERFACE)
target_link_libraries(stereovp_systemc INTERFACE PkgConfig::SYSTEMC)
# TLM-2.0 headers ship inside libsystemc-dev (tlm.h, tlm_utils/); nothing more to find.
find_path(TLM_INCLUDE_DIR tlm.h HINTS ${SYSTEMC_INCLUDE_DIRS} REQUIRED)
target_include_directories(stereovp_systemc SYSTEM INTERFACE ${TLM_INCLUDE_DIR})
target_compile_definitions(stereovp_systemc INTERFACE SC_INCLUDE_DYNAMIC_PROCESSES)

find_package(verilator 5 REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # gzip-compressed traces (.json.gz)
