#include "app/MemoryReserve.h"

#include <sys/mman.h>

#include <atomic>
#include <new>

namespace amos::app {
namespace {

// mmap'd and never touched: it holds address space (RLIMIT_AS) and commit, not pages.
std::atomic<void*> reserve{nullptr};
std::size_t reserveBytes = 0;

// operator new calls this when it cannot allocate. The reserve is released once and the
// failure thrown at once, so it is reported where memory first ran out, and the unwinding
// that follows has the reserve.
void onAllocationFailure() {
  if (void* p = reserve.exchange(nullptr)) ::munmap(p, reserveBytes);
  throw std::bad_alloc();
}

}  // namespace

void installMemoryReserve() {
  if (reserve) return;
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
