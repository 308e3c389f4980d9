#pragma once
// A per-thread ceiling on single heap allocations while untrusted binary input is decoded
// (private to io/). MRPT's deserializers size a buffer from a length field before they read
// the data, and zero-fill it, so one flipped byte in a rawlog can make a length ask for
// gigabytes. With the cap, such a request fails with std::bad_alloc at once.
//
// The ceiling is enforced by allocation_hooks.cpp (global operator new and aligned_alloc, which
// MRPT's aligned vectors use), linked into the executables that read rawlogs: the agtrack app
// and the fuzz targets. In a program without the hooks the cap is inert (refused() stays 0).

#include <cstddef>

namespace agtrack {

class AllocationCap {
 public:
  /// Refuses single allocations above `max_bytes` on this thread until destroyed.
  explicit AllocationCap(std::size_t max_bytes);
  ~AllocationCap();
  AllocationCap(const AllocationCap&) = delete;
  AllocationCap& operator=(const AllocationCap&) = delete;

  /// The largest request refused on this thread since construction (0 = none).
  std::size_t refused() const;

 private:
  std::size_t previous_;
};

/// For the hooks: true when no cap is active or `bytes` is within it; otherwise remembers the
/// request for refused() and returns false.
bool allocationAllowed(std::size_t bytes) noexcept;

}  // namespace agtrack
