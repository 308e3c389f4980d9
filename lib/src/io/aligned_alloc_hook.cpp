// aligned_alloc that honours AllocationCap (allocation_cap.hpp); part of the object library
// agtrack_allocation_hooks with allocation_hooks.cpp. MRPT's aligned vectors (the ranges of a
// laser scan) allocate through it and do not check for null, and std::vector expects its
// allocator to throw, so a refused request throws std::bad_alloc. This file must not include
// <cstdlib>: the C declaration there is noexcept, which would turn the throw into terminate.
// The real allocation is glibc's, or AddressSanitizer's interceptor in a sanitizer build, so
// its checks stay in force.

#include <cstddef>
#include <new>

#include "allocation_cap.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define AGTRACK_HOOKS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AGTRACK_HOOKS_ASAN 1
#endif
#endif

#ifdef AGTRACK_HOOKS_ASAN
extern "C" void* __interceptor_aligned_alloc(std::size_t alignment, std::size_t size);
#define AGTRACK_REAL_ALIGNED_ALLOC __interceptor_aligned_alloc
#else
extern "C" void* __libc_memalign(std::size_t alignment, std::size_t size);
#define AGTRACK_REAL_ALIGNED_ALLOC __libc_memalign
#endif

extern "C" void* aligned_alloc(std::size_t alignment, std::size_t size) {
  if (!agtrack::allocationAllowed(size)) throw std::bad_alloc();
  return AGTRACK_REAL_ALIGNED_ALLOC(alignment, size);
}
