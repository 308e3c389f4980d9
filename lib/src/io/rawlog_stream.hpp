#pragma once
// Streaming a rawlog entry by entry with errors that name the entry (private to io/).

#include <mrpt/serialization/CSerializable.h>

#include <functional>
#include <string>

namespace agtrack {

/// Calls `visit(object, entry index)` for every serialized object of the rawlog at `path`,
/// in file order, holding one object at a time. Throws DataError naming the file and the entry
/// for an unreadable file, a truncated entry (the file ends inside it: MRPT's own reader would
/// return the partial contents as success) or a corrupt one.
void forEachRawlogEntry(
    const std::string& path,
    const std::function<void(const mrpt::serialization::CSerializable::Ptr&, size_t)>& visit);

/// A bool member of a decoded object, read as its stored byte: MRPT reads a bool as raw bytes,
/// so a corrupt file can leave a value that is neither 0 nor 1, and reading that as a bool is
/// undefined behaviour. Throws DataError naming `where` and `field` for any other byte.
bool decodedBool(const bool& stored, const std::string& where, const char* field);

}  // namespace agtrack
