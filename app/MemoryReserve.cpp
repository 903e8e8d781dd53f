#include "app/MemoryReserve.h"

#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>

namespace amos::app {
namespace {

// mmap'd and never touched: it holds address space (RLIMIT_AS) and commit, not pages.
std::atomic<void*> reserve{nullptr};
std::size_t reserveBytes = 0;
const char* commandName = "";
std::terminate_handler previousTerminate = nullptr;

// operator new calls this when it cannot allocate. The reserve is released once and the
// failure thrown at once, so it is reported where memory first ran out, and the unwinding
// that follows has the reserve.
void onAllocationFailure() {
  if (void* p = reserve.exchange(nullptr)) ::munmap(p, reserveBytes);
  throw std::bad_alloc();
}

void say(const char* s) {
  if (::write(2, s, std::strlen(s)) < 0) return;  // nothing else can be done about stderr here
}

// A bad_alloc that reached a noexcept boundary (a destructor, a thread's function): the same
// message as main's (fixed text, no allocation), exit 1; anything else: the default handler.
[[noreturn]] void onTerminate() {
  if (const std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::bad_alloc&) {
      say("amos ");
      say(commandName);
      say(": error: out of memory (std::bad_alloc): the address-space limit (ulimit -v) or the machine's memory is "
          "exhausted (it ran out where it could not be handled: temporary files may be left)\n");
      ::_exit(1);
    } catch (...) {
    }
  }
  if (previousTerminate) previousTerminate();
  std::abort();
}

}  // namespace

void installMemoryReserve(const char* command) {
  if (reserve) return;
  commandName = command;
  previousTerminate = std::set_terminate(onTerminate);
  // Under a limit just above what amos needs to start, a smaller reserve still does.
  for (std::size_t bytes = kMemoryReserveBytes; bytes >= kMinMemoryReserveBytes; bytes /= 2) {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) continue;
    reserveBytes = bytes;
    reserve = p;
    std::set_new_handler(onAllocationFailure);
    return;
  }
}

}  // namespace amos::app
