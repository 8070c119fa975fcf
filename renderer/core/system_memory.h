// The machine's physical memory: what the default host budgets (a quarter of it) are taken from.
#pragma once

#include <unistd.h>

#include <cstdint>

namespace tfs {

/// Bytes of physical memory (4 GiB when the system does not say).
inline std::uint64_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0
             ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
             : std::uint64_t{4} << 30;
}

}  // namespace tfs
