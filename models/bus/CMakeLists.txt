# MMIO side: register objects and blocks (TLM-2.0 targets) and the router. The register
# descriptions come from the generated regmap_gen.h (platform/regmap.rdl, scripts/regmap/generate.sh).
add_library(stereovp_bus STATIC register.cpp router.cpp)
target_include_directories(stereovp_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stereovp_bus PUBLIC stereovp_systemc stereovp_time_sc stereovp_regmap_headers)
target_compile_options(stereovp_bus PRIVATE ${STEREOVP_WARNINGS})
