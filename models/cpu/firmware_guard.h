#pragma once
// Crash containment for host-compiled firmware. Firmware C code runs inside the simulator's
// process, on the firmware runner's SystemC thread; a fault in it (NULL dereference, bus error,
// integer division by zero, illegal instruction, stack overflow into the thread's guard page)
// would kill the whole run. While FirmwareGuard::run executes the entry point, SIGSEGV, SIGBUS,
// SIGFPE and SIGILL are caught on an alternate signal stack; a fault raised on the simulation's
// OS thread while *firmware code* runs (not inside a HAL call: see enter_hal/leave_hal) unwinds
// with siglongjmp to run(), which reports it as a crash instead of returning an exit code.
//
// Limits (docs/firmware.md): the frames skipped are the firmware's own (C code: nothing to
// destroy; C++ firmware loses its destructors, and memory it allocated leaks); a fault inside a
// HAL call or anywhere else in the simulator is not the firmware's and gets the disposition it
// had before (a crash of stereovp); abort() and other asynchronous signals are not caught;
// a fault while the firmware's C library call holds a lock (e.g. inside malloc) may leave that
// lock held, which only matters if the rest of the run takes it again.
#include <cstdint>
#include <string>

namespace stereovp::cpu {

struct FirmwareCrash {
  int signal = 0;
  int code = 0;                // si_code
  std::uintptr_t address = 0;      // si_addr: the faulting address (SIGSEGV, SIGBUS) or instruction
  std::uintptr_t instruction = 0;  // the faulting instruction (0 where unknown)
  // e.g. "SIGSEGV (invalid memory access at 0x0, instruction at libfw.so+0x11c3)"
  std::string describe() const;
};

class FirmwareGuard {
 public:
  // Calls entry() with the fault handlers installed; true with *exit_code set when it returned,
  // false with *crash set when it faulted. One guarded call at a time per process.
  static bool run(int (*entry)(void), int* exit_code, FirmwareCrash* crash);
  // The firmware calls into the platform (a HAL call) and returns from it: faults in between are
  // the platform's. Nested calls count.
  static void enter_hal();
  static void leave_hal();
};

}  // namespace stereovp::cpu
