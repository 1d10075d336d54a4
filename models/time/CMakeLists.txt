# The one time vocabulary (header only): ps_t, kNever, kPsPerSecond, Clock, EdgeCalc in time.h
# (plain C++), now_ps() and sc_ps() on SystemC's clock in sc_now.h.
add_library(stereovp_time INTERFACE)
target_include_directories(stereovp_time INTERFACE ${PROJECT_SOURCE_DIR}/models)

add_library(stereovp_time_sc INTERFACE)
target_link_libraries(stereovp_time_sc INTERFACE stereovp_time stereovp_systemc)
