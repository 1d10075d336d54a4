# The asan preset (STEREOVP_SANITIZE): the project's own code under ASan + UBSan, the code Verilator
# generates from the RTL (and its runtime) without. The RTL is proven by the release build's cycle-
# exact suites; a report inside its generated evaluation code would be about Verilator's output, not
# about the code under test. Each Verilated library gets back exactly the compile line of the
# release build (the preset is Release; the sanitizer options, -O2 and -g are removed again), so
# its objects are the release build's, from ccache: compiled on their own, with the debug info
# RelWithDebInfo gave them, one trace file took 6 to 19 minutes (docs/testing.md).
# Called once every target is defined: each target that compiles verilated.cpp is a Verilated
# library; every other C++ source in it would lose its instrumentation, so there must be none.
function(stereovp_sanitize_skip_verilated dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(sources ${target} SOURCES)
    if(NOT sources MATCHES "/verilated\\.cpp(;|$)")
      continue()
    endif()
    foreach(source IN LISTS sources)
      if(source MATCHES "\\.(c|cc|cpp|cxx)$" AND NOT source MATCHES "^(${VERILATOR_ROOT}|${CMAKE_BINARY_DIR})/")
        message(FATAL_ERROR "stereovp: the Verilated library ${target} compiles ${source}, "
          "which the asan build would leave uninstrumented (cmake/Sanitizers.cmake)")
      endif()
    endforeach()
    get_target_property(options ${target} COMPILE_OPTIONS)
    list(REMOVE_ITEM options ${STEREOVP_SANITIZE_OPTIONS})
    set_property(TARGET ${target} PROPERTY COMPILE_OPTIONS ${options})
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    stereovp_sanitize_skip_verilated(${subdir})
  endforeach()
endfunction()

# Every program that links SystemC gets tests/sanitizers/systemc_main_stack.cpp (its symbol is
# made undefined so that the linker takes the object from the archive): it repairs ASan's record of
# the main thread's stack at exit, which Debian's libsystemc leaves on a coroutine's stack.
add_library(stereovp_asan_systemc STATIC ${PROJECT_SOURCE_DIR}/tests/sanitizers/systemc_main_stack.cpp)
target_compile_options(stereovp_asan_systemc PRIVATE ${STEREOVP_WARNINGS})
target_link_libraries(stereovp_systemc INTERFACE stereovp_asan_systemc)
target_link_options(stereovp_systemc INTERFACE "LINKER:--undefined=stereovp_asan_systemc_main_stack")
