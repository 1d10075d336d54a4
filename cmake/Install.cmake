# Installing stereovp (cmake --install build --prefix DIR) and its Debian package (cpack -G DEB):
#   bin/stereovp
#   include/stereovp/            the firmware SDK headers (sw/sdk/CMakeLists.txt stages them)
#   lib/libstereovp_fw.a         the SDK's drivers, boot/streaming application and checks
#   lib/cmake/stereovp/          the CMake package (stereovp::stereovp, stereovp::firmware)
#   share/doc/stereovp/          README and docs/
#   share/stereovp/examples/     the out-of-tree firmware example (examples/firmware)
#   share/bash-completion/completions/stereovp
include(CMakePackageConfigHelpers)

set(STEREOVP_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stereovp)

install(TARGETS stereovp EXPORT stereovpTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS stereovp_sdk EXPORT stereovpTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${STEREOVP_SDK_INCLUDE_DIR}/stereovp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT stereovpTargets NAMESPACE stereovp:: DESTINATION ${STEREOVP_CMAKE_INSTALL_DIR})

file(STRINGS ${PROJECT_SOURCE_DIR}/sw/sdk/firmware_abi.h _abi REGEX "^#define STEREOVP_FIRMWARE_ABI_VERSION ")
string(REGEX MATCH "[0-9]+" STEREOVP_FIRMWARE_ABI_VERSION "${_abi}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/stereovpConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/stereovpConfig.cmake INSTALL_DESTINATION ${STEREOVP_CMAKE_INSTALL_DIR})
# 0.x: a minor version may break the SDK.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/stereovpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/stereovpConfig.cmake ${CMAKE_BINARY_DIR}/cmake/stereovpConfigVersion.cmake
  DESTINATION ${STEREOVP_CMAKE_INSTALL_DIR})

install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(DIRECTORY examples/firmware DESTINATION ${CMAKE_INSTALL_DATADIR}/stereovp/examples)
install(FILES ${STEREOVP_BASH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# ---------------------------------------------------------------- Debian package
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME stereovp)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SystemC/TLM-2.0 virtual platform of an FPGA stereo depth-map system")
set(CPACK_PACKAGE_DESCRIPTION "The whole DE2-70 stereo board (two D5M cameras, async FIFOs, the multi-port \
memory controller, SSRAM, the SAD processing unit as Verilated RTL or a C++ model, VGA) at transaction speed, \
with the firmware SDK to build and run your own firmware on it.")
set(CPACK_PACKAGE_CONTACT "stereovp maintainers" CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ${CMAKE_INSTALL_BINDIR}/stereovp)  # not the SDK's static library
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # stereovp_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION electronics)
# The runtime libraries' packages (SystemC, OpenCV, libstdc++ ...) from the binary's own
# dependencies, with the versions its symbols need (dpkg-shlibdeps).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Building a firmware needs a C compiler and CMake; running the platform does not.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, gcc, bash-completion")
include(CPack)
