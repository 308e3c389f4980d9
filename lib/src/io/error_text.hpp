#pragma once
// The human part of an exception message (private to the library).

#include <string>

namespace agtrack {

/// MRPT exceptions carry a banner, "Message: ...", the source location and a call-stack dump;
/// this returns the message alone (its first line). Other text comes back up to its first line.
std::string errorMessageOnly(const std::string& what);

}  // namespace agtrack
