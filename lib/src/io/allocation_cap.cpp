#include "allocation_cap.hpp"

#include <algorithm>

namespace agtrack {

namespace {
// Trivial types: usable from operator new at any time after the thread starts.
thread_local std::size_t t_cap = 0;        // 0 = no cap
thread_local std::size_t t_total_cap = 0;  // 0 = no cap
thread_local std::size_t t_total = 0;
thread_local std::size_t t_refused = 0;
thread_local bool t_refused_total = false;

// Once the sum has been refused the decoder unwinds, and its exception messages need memory:
// that much more is allowed after the first refusal.
constexpr std::size_t kUnwindReserve = std::size_t{16} << 20;
}  // namespace

AllocationCap::AllocationCap(std::size_t max_bytes, std::size_t max_total_bytes)
    : previous_cap_(t_cap), previous_total_cap_(t_total_cap), previous_total_(t_total) {
  t_cap = max_bytes;
  t_total_cap = max_total_bytes;
  t_total = 0;
  t_refused = 0;
  t_refused_total = false;
}

AllocationCap::~AllocationCap() {
  t_cap = previous_cap_;
  t_total_cap = previous_total_cap_;
  t_total = previous_total_ + t_total;  // an enclosing cap counts what was made under this one
}

std::size_t AllocationCap::refused() const { return t_refused; }

bool AllocationCap::refusedTotal() const { return t_refused_total; }

bool allocationAllowed(std::size_t bytes) noexcept {
  if (t_cap == 0 && t_total_cap == 0) return true;
  if (t_cap != 0 && bytes > t_cap) {
    t_refused = std::max(t_refused, bytes);
    return false;
  }
  const std::size_t total_cap =
      t_refused_total ? t_total_cap + kUnwindReserve : t_total_cap;  // no overflow: caps < 1 TiB
  if (t_total_cap != 0 && (bytes > total_cap || t_total > total_cap - bytes)) {
    t_refused = std::max(t_refused, bytes);
    t_refused_total = true;
    return false;
  }
  t_total += bytes;
  return true;
}

}  // namespace agtrack
