#include "allocation_cap.hpp"

#include <algorithm>

namespace agtrack {

namespace {
// Trivial types: usable from operator new at any time after the thread starts.
thread_local std::size_t t_cap = 0;  // 0 = no cap
thread_local std::size_t t_refused = 0;
}  // namespace

AllocationCap::AllocationCap(std::size_t max_bytes) : previous_(t_cap) {
  t_cap = max_bytes;
  t_refused = 0;
}

AllocationCap::~AllocationCap() { t_cap = previous_; }

std::size_t AllocationCap::refused() const { return t_refused; }

bool allocationAllowed(std::size_t bytes) noexcept {
  if (t_cap == 0 || bytes <= t_cap) return true;
  t_refused = std::max(t_refused, bytes);
  return false;
}

}  // namespace agtrack
