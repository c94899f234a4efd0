#pragma once
// Pre-checks of OFF and PLY files before CGAL reads them. CGAL (Debian's 5.5) sizes its
// vectors from counts in the file before it reads what they count: the header's vertex and
// face counts, and each face's vertex count; so a 40-byte file that declares 2^31 vertices or
// one face of 10^9 vertices makes it allocate gigabytes. Its PLY reader also dereferences null
// for a property before any element or a vertex coordinate that is not float or double. These
// checks walk the file with the same reads as CGAL but store nothing, and refuse, with one
// line, a count that the rest of the file cannot hold.
#include <cstdint>
#include <string>

namespace medialoop {

// Throws InputError when the OFF header's vertex or face count is negative or more than the
// bytes after the header can hold (ASCII: 2 bytes per coordinate and per face; binary: 4), or
// a face's vertex count is more than the file can hold. Reads with CGAL's File_scanner_OFF;
// leaves files it cannot parse to CGAL, which then fails with the generic message.
void checkOffHeader(const std::string& path, std::uintmax_t fileSize);

// Throws InputError for a property before any element, a negative element count, element
// counts whose items (binary: the properties' sizes; ASCII: 2 bytes per value; at least one
// byte per item) do not fit in the bytes after end_header, a vertex x/y/z that is not float
// or double (a halfedge source/target not uint), or a list whose count the bytes left cannot
// hold.
void checkPlyHeader(const std::string& path, std::uintmax_t fileSize);

// For an OBJ file CGAL could not read: the first vertex line with a word that is not a number
// ("vertex 3 has 'nan' where a coordinate should be ..."), or empty if every one reads.
std::string objVertexProblem(const std::string& path);

}  // namespace medialoop
