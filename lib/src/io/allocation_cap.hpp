#pragma once
// A per-thread ceiling on heap allocations while untrusted binary input is decoded (private to
// io/). MRPT's deserializers size a container from a length field before they read the data,
// and zero-fill it, so one flipped byte in a rawlog can make a length ask for gigabytes: either
// in one piece (a vector) or in many small ones (a deque of observations grows chunk by chunk).
// With the cap, such a request fails with std::bad_alloc at once. Two limits: the size of one
// allocation, and the sum of all allocations made since the cap was set (frees are not
// subtracted: the sum bounds the work and the peak memory of one decode).
//
// The ceiling is enforced by allocation_hooks.cpp (global operator new and aligned_alloc, which
// MRPT's aligned vectors use), linked into the executables that read rawlogs: the agtrack app
// and the fuzz targets. In a program without the hooks the cap is inert (refused() stays 0).

#include <cstddef>

namespace agtrack {

class AllocationCap {
 public:
  /// Refuses, on this thread until destroyed, single allocations above `max_bytes` and any
  /// allocation that would take the sum since construction above `max_total_bytes`.
  AllocationCap(std::size_t max_bytes, std::size_t max_total_bytes);
  ~AllocationCap();
  AllocationCap(const AllocationCap&) = delete;
  AllocationCap& operator=(const AllocationCap&) = delete;

  /// The largest single request refused on this thread since construction (0 = none).
  std::size_t refused() const;
  /// True when a request was refused because the sum would have passed `max_total_bytes`.
  bool refusedTotal() const;

 private:
  std::size_t previous_cap_;
  std::size_t previous_total_cap_;
  std::size_t previous_total_;
};

/// For the hooks: true when no cap is active or `bytes` is within it (and then counts it in the
/// sum); otherwise remembers the request for refused() and returns false.
bool allocationAllowed(std::size_t bytes) noexcept;

}  // namespace agtrack
