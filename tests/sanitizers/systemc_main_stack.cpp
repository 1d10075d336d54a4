// Linked into every SystemC program of the asan build (cmake/Sanitizers.cmake): tell ASan again
// that the main thread runs on its own stack -- at exit, before LeakSanitizer scans the threads,
// and when the board's sc_start returns (platform/board.cpp calls the resync function below).
//
// Debian's libsystemc 2.3.4 (QuickThreads) announces its coroutine switches to ASan only in part:
// sc_cor_pkg_qt::yield calls __sanitizer_start_switch_fiber, but sc_cor_pkg_qt::abort -- the
// switch away from an SC_THREAD whose function returned -- calls nothing, and the main
// coroutine's stack is announced as 0 bytes at address 0. After such a run ASan's record of the
// main thread's stack is a (finished) coroutine's mmap'd stack or empty, and LeakSanitizer then
// either faults on that stack's guard page ("Tracer caught signal 11") or does not scan the main
// stack at all; and an exception thrown after sc_start (a PNG the run could not write) made ASan
// skip unpoisoning the stack ("ignoring requested __asan_handle_no_return") and report a false
// stack-use-after-scope. docs/testing.md, "SystemC under ASan".
#include <pthread.h>
#include <sanitizer/asan_interface.h>
#include <sanitizer/common_interface_defs.h>

#include <cstdint>
#include <cstdlib>

extern "C" {
// Referenced by the link option -Wl,--undefined=... so that the linker keeps this file.
int stereovp_asan_systemc_main_stack = 0;
void stereovp_asan_systemc_main_stack_resync();
}

extern "C" void stereovp_asan_systemc_main_stack_resync() {
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0) return;
  void* bottom = nullptr;
  std::size_t size = 0;
  const bool known = pthread_attr_getstack(&attr, &bottom, &size) == 0;
  pthread_attr_destroy(&attr);
  if (!known) return;
  void* fake_stack = nullptr;
  __sanitizer_start_switch_fiber(&fake_stack, bottom, size);
  __sanitizer_finish_switch_fiber(fake_stack, nullptr, nullptr);
  // An exception thrown while ASan's record was wrong was unwound without unpoisoning the frames
  // it left (ASan warns "ignoring requested __asan_handle_no_return"): clear the stack below this
  // frame, which holds nothing live, as ASan itself does above the frame of a throw.
  char here = 0;
  const auto low = reinterpret_cast<std::uintptr_t>(bottom);
  const auto high = (reinterpret_cast<std::uintptr_t>(&here) - 4096) & ~std::uintptr_t(4095);
  if (high > low) __asan_unpoison_memory_region(bottom, high - low);
}

namespace {

// Registered after ASan's own exit handler (installed when the runtime starts), so it runs first.
const int registered = std::atexit(stereovp_asan_systemc_main_stack_resync);

}  // namespace
