# The firmware SDK: what a firmware engineer builds an out-of-tree firmware against
# (docs/firmware.md, "Your own firmware"). Installed as include/stereovp/ (headers) and the
# static library stereovp::firmware (drivers, boot/streaming application, checks; position
# independent, to be linked into a firmware shared object). The HAL is not in it: the stereovp
# executable provides the HAL functions when it loads the firmware.

# The generated register headers the SDK ships (the firmware's stereovp_regs.h over
# peakrdl-cheader's stereovp_regmap.h, committed in platform/generated/): this variable is the one
# place that says where they come from.
set(STEREOVP_SDK_GENERATED_HEADERS ${STEREOVP_REGMAP_DIR}/stereovp_regs.h ${STEREOVP_REGMAP_DIR}/stereovp_regmap.h)

set(STEREOVP_SDK_HEADERS
    ${CMAKE_CURRENT_SOURCE_DIR}/firmware.h
    ${CMAKE_CURRENT_SOURCE_DIR}/firmware_abi.h
    ${PROJECT_SOURCE_DIR}/sw/hal/hal.h
    ${PROJECT_SOURCE_DIR}/sw/hal/fw_check.h
    ${PROJECT_SOURCE_DIR}/sw/scenarios/common/stereo_app.h)
file(GLOB _driver_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sw/drivers/*.h)
list(APPEND STEREOVP_SDK_HEADERS ${_driver_headers} ${STEREOVP_SDK_GENERATED_HEADERS})

# The headers as installed, staged in the build tree: in-tree firmware (tests) includes
# <stereovp/firmware.h> exactly as an installed one does.
set(_staged "")
foreach(h ${STEREOVP_SDK_HEADERS})
  get_filename_component(_n ${h} NAME)
  list(APPEND _staged ${STEREOVP_SDK_INCLUDE_DIR}/stereovp/${_n})
endforeach()
add_custom_command(
  OUTPUT ${_staged}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${STEREOVP_SDK_INCLUDE_DIR}/stereovp
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${STEREOVP_SDK_HEADERS} ${STEREOVP_SDK_INCLUDE_DIR}/stereovp/
  DEPENDS ${STEREOVP_SDK_HEADERS}
  COMMENT "Staging the firmware SDK headers"
  VERBATIM)
add_custom_target(stereovp_sdk_headers DEPENDS ${_staged})

set(_sdk_sources hal/fw_check.c scenarios/common/stereo_app.c ${STEREOVP_FW_DRIVERS})
list(TRANSFORM _sdk_sources PREPEND ${PROJECT_SOURCE_DIR}/sw/)
add_library(stereovp_sdk STATIC ${_sdk_sources})
add_library(stereovp::firmware ALIAS stereovp_sdk)
add_dependencies(stereovp_sdk stereovp_sdk_headers)
# Hidden: the firmware's own copies of the drivers bind inside the firmware and export nothing.
set_target_properties(stereovp_sdk PROPERTIES
  OUTPUT_NAME stereovp_fw EXPORT_NAME firmware
  C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_include_directories(stereovp_sdk
  PRIVATE ${STEREOVP_SDK_INCLUDE_DIR}/stereovp
  INTERFACE $<BUILD_INTERFACE:${STEREOVP_SDK_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(stereovp_sdk PRIVATE ${STEREOVP_FW_C_WARNINGS})

