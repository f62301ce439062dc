#pragma once
// Writing a file so that a reader, or a process killed during the write, never leaves or sees
// half of it: the text goes to PATH.tmp, which is renamed to PATH (one step on POSIX).
#include <string>

namespace glocal {

// Throws std::runtime_error naming the path on an I/O error (no such folder, a full disk, no
// permission); PATH is then untouched.
void writeFileAtomically(const std::string& path, const std::string& text);

// Whether PATH can be written (its folder exists and takes a new file), tried by writing and
// removing PATH.tmp; the reason otherwise. For a check before a long run starts.
std::string unwritableReason(const std::string& path);

}  // namespace glocal
