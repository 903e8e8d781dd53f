// Out of memory without std::terminate (issue 33, class 7). nlohmann::json allocates while it
// destroys an object or array (it flattens the tree into a std::vector), so a std::bad_alloc
// that unwinds through partly built JSON would throw again inside a destructor: terminate.
// A reserve of address space is taken at start; the first failed operator new releases it and
// throws std::bad_alloc, so the unwinding, the destructors and the error report have memory.
// When memory runs out first inside such a destructor (noexcept: terminate at once), a
// terminate handler still turns the bad_alloc into the out-of-memory message and exit 1.
#pragma once

#include <cstddef>

namespace amos::app {

inline constexpr std::size_t kMemoryReserveBytes = 16u << 20, kMinMemoryReserveBytes = 2u << 20;

// Maps the reserve (16 MiB, else the largest half of it down to 2 MiB that fits: malloc maps at
// least 1 MiB when its heap cannot grow) and installs the new-handler and the terminate handler,
// once; `command` (kept, not copied) names the subcommand in the message. Without a reserve (a
// limit within 2 MiB of what amos needs to start) allocation failures throw as usual.
void installMemoryReserve(const char* command);

}  // namespace amos::app
