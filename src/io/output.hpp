#pragma once
// Output files are written atomically (temp file in the same directory + rename): a failed run
// never leaves a partial file (interface.md).
#include <string>

namespace luding::io {

// Hidden temporary next to `file` (same filesystem, so rename is atomic).
std::string temp_sibling(const std::string& file);

void write_atomic(const std::string& file, const std::string& text);

}  // namespace luding::io
