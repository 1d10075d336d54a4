#include "cpu/firmware_guard.h"

#include <dlfcn.h>
#include <pthread.h>
#include <setjmp.h>
#include <signal.h>
#include <ucontext.h>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace stereovp::cpu {

namespace {

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL};
constexpr std::size_t kAltStackBytes = 256 * 1024;

// Shared with the handler. The guard runs on one thread; the handler checks that it is that one.
sigjmp_buf g_jump;
volatile sig_atomic_t g_armed = 0;     // inside run()'s call of the entry point
volatile sig_atomic_t g_hal_depth = 0; // > 0 while the platform's HAL code runs
pthread_t g_thread;
FirmwareCrash g_crash;
struct sigaction g_old[std::size(kSignals)];

int slot(int sig) {
  for (std::size_t i = 0; i < std::size(kSignals); ++i)
    if (kSignals[i] == sig) return int(i);
  return -1;
}

std::uintptr_t instruction(void* context) {
  const auto* uc = static_cast<const ucontext_t*>(context);
#if defined(__x86_64__)
  return std::uintptr_t(uc->uc_mcontext.gregs[REG_RIP]);
#elif defined(__aarch64__)
  return std::uintptr_t(uc->uc_mcontext.pc);
#else
  (void)uc;
  return 0;
#endif
}

void on_fault(int sig, siginfo_t* info, void* context) {
  if (g_armed && g_hal_depth == 0 && pthread_equal(pthread_self(), g_thread)) {
    g_armed = 0;
    g_crash.signal = sig;
    g_crash.code = info->si_code;
    g_crash.address = reinterpret_cast<std::uintptr_t>(info->si_addr);
    g_crash.instruction = instruction(context);
    siglongjmp(g_jump, 1);
  }
  // Not the firmware's fault: the disposition it had before this guard. A hardware fault repeats
  // when the instruction is restarted on return; a sent signal is raised again.
  const int i = slot(sig);
  sigaction(sig, &g_old[i], nullptr);
  if (info->si_code <= 0) raise(sig);
}

}  // namespace

namespace {
// "libfw.so+0x11c3": the object and offset addr2line takes (-e libfw.so 0x11c3).
std::string where(std::uintptr_t pc) {
  char buf[64];
  Dl_info di{};
  if (pc && dladdr(reinterpret_cast<void*>(pc), &di) && di.dli_fname) {
    std::snprintf(buf, sizeof buf, "+0x%llx", static_cast<unsigned long long>(pc - std::uintptr_t(di.dli_fbase)));
    const std::string file = di.dli_fname;
    return file.substr(file.find_last_of('/') + 1) + buf;
  }
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(pc));
  return buf;
}
}  // namespace

std::string FirmwareCrash::describe() const {
  char addr[32];
  std::snprintf(addr, sizeof addr, "0x%llx", static_cast<unsigned long long>(address));
  const std::string at = ", instruction at " + where(instruction) + ")";
  switch (signal) {
    case SIGSEGV:
      return std::string("SIGSEGV (") + (code == SEGV_ACCERR ? "access to protected memory at " : "invalid memory access at ") +
             addr + at;
    case SIGBUS: return std::string("SIGBUS (bus error at ") + addr + at;
    case SIGFPE: return std::string("SIGFPE (") + (code == FPE_INTDIV ? "integer division by zero" : "arithmetic fault") + at;
    case SIGILL: return std::string("SIGILL (illegal instruction") + at;
  }
  return "signal " + std::to_string(signal);
}

void FirmwareGuard::enter_hal() { g_hal_depth = g_hal_depth + 1; }
void FirmwareGuard::leave_hal() { g_hal_depth = g_hal_depth - 1; }

bool FirmwareGuard::run(int (*entry)(void), int* exit_code, FirmwareCrash* crash) {
  if (g_armed) throw std::logic_error("FirmwareGuard::run is not reentrant");
  // The handler's own stack: a stack overflow leaves none on the faulting one.
  static std::vector<char> alt_stack(kAltStackBytes);
  stack_t alt{}, old_alt{};
  alt.ss_sp = alt_stack.data();
  alt.ss_size = alt_stack.size();
  sigaltstack(&alt, &old_alt);
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_sigaction = on_fault;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  for (std::size_t i = 0; i < std::size(kSignals); ++i) sigaction(kSignals[i], &sa, &g_old[i]);
  g_thread = pthread_self();
  g_hal_depth = 0;
  auto restore = [&old_alt] {
    for (std::size_t i = 0; i < std::size(kSignals); ++i) sigaction(kSignals[i], &g_old[i], nullptr);
    sigaltstack(&old_alt, nullptr);
  };
  // sigsetjmp(…, 1) saves the signal mask: the jump out of the handler unblocks the signal.
  if (sigsetjmp(g_jump, 1) != 0) {
    *crash = g_crash;
    restore();
    return false;
  }
  g_armed = 1;
  const int rc = entry();
  g_armed = 0;
  restore();
  *exit_code = rc;
  return true;
}

}  // namespace stereovp::cpu
