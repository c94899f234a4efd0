#pragma once
// Pre-checks of OFF and PLY headers before CGAL reads the file. CGAL (Debian's 5.5) sizes its
// vectors from the header's counts before it reads a single element, so a 40-byte file that
// declares 2^31 vertices makes it allocate gigabytes; and its PLY reader crashes on a property
// before any element. These checks read only the header and refuse, with one line, counts that
// the rest of the file cannot hold: every element needs at least a few bytes of the file.
#include <cstdint>
#include <string>

namespace medialoop {

// Throws InputError when the OFF header's vertex or face count is negative or larger than the
// bytes after the header can hold (ASCII: 2 bytes per coordinate and per face; binary: 4).
// Leaves headers it cannot parse to CGAL, which then fails with the generic message.
void checkOffHeader(const std::string& path, std::uintmax_t fileSize);

// Throws InputError for a property before any element, a negative element count, or element
// counts whose items (binary: the properties' sizes; ASCII: 2 bytes per property; at least
// one byte per item) do not fit in the bytes after end_header.
void checkPlyHeader(const std::string& path, std::uintmax_t fileSize);

}  // namespace medialoop
