include(${PROJECT_SOURCE_DIR}/cmake/StereovpTest.cmake)
# Mirrors models/ and rtl/.
add_subdirectory(golden)
add_subdirectory(cli)
