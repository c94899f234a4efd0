#include "mesh/MeshHeaderCheck.h"
#include "medialoop/base/Errors.h"

#include <CGAL/IO/OFF/File_scanner_OFF.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace medialoop {

static std::uintmax_t bytesAfter(std::ifstream& in, std::uintmax_t fileSize) {
    const std::streamoff pos = in.tellg();
    if (pos < 0 || std::uintmax_t(pos) > fileSize) return 0;
    return fileSize - std::uintmax_t(pos);
}

// ---- OFF ------------------------------------------------------------------------------

// The counts as CGAL stores them (a negative int header value becomes a huge size_t), shown
// as the header had them.
static std::string headerCount(std::size_t n) {
    return n > std::size_t(std::numeric_limits<std::int32_t>::max()) ? std::to_string(std::int32_t(std::uint32_t(n)))
                                                                     : std::to_string(n);
}

// Walks the file with CGAL's own OFF scanner (the parser read_polygon_soup uses), storing
// nothing: the header's counts against the bytes after it, then every face's vertex count
// against the file size, because CGAL resizes each face to that count before reading it.
void checkOffHeader(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path);
    CGAL::File_scanner_OFF scanner(in, false);
    if (in.fail()) return;  // CGAL refuses the header itself
    const std::size_t vertices = scanner.size_of_vertices(), faces = scanner.size_of_facets();
    const auto tooBig = [](std::size_t n) { return n > std::size_t(std::numeric_limits<std::int32_t>::max()); };
    if (tooBig(vertices) || tooBig(faces))
        throw InputError("corrupt or unreadable off file: " + path + " (negative " + (tooBig(vertices) ? "vertex" : "face") +
                         " count " + headerCount(tooBig(vertices) ? vertices : faces) + " in the header)");

    // Lower bounds per element: a coordinate or a face's size is a 4-byte binary number, or
    // in ASCII at least one character and a separator.
    const std::uint64_t coordinates = scanner.is_homogeneous() ? 4 : 3;
    const std::uint64_t perNumber = scanner.binary() ? 4 : 2;
    const std::uint64_t needed = vertices * coordinates * perNumber + faces * perNumber;
    const std::uintmax_t after = bytesAfter(in, fileSize);
    if (needed > after + (scanner.binary() ? 0 : 1))  // the last separator may be the end of file
        throw InputError("corrupt or unreadable off file: " + path + " (header declares " + std::to_string(vertices) +
                         " vertices and " + std::to_string(faces) + " faces, more than the " + std::to_string(after) +
                         " bytes after it can hold)");

    // The same reads as CGAL::IO::internal::read_OFF, without the storage.
    for (std::size_t i = 0; i < vertices; ++i) {
        double x, y, z, w;
        scanner.scan_vertex(x, y, z, w);
        if (scanner.has_normals()) scanner.scan_normal(x, y, z);
        if (scanner.has_vcolors()) {
            unsigned char r, g, b;
            scanner.scan_color(r, g, b);
        }
        if (scanner.has_textures()) scanner.scan_texture(x, y);
        if (!in.good()) return;
    }
    // A face of N vertices needs N indices of at least 2 bytes each (4 in binary).
    for (std::size_t f = 0; f < faces; ++f) {
        std::size_t size = std::size_t(-1);
        scanner.scan_facet(size, f);
        if ((!in.eof() && !in.good()) || size == std::size_t(-1)) return;
        if (size > fileSize / 2)
            throw InputError("corrupt or unreadable off file: " + path + " (face " + std::to_string(f) + " declares " +
                             std::to_string(size) + " vertices, more than the file's " + std::to_string(fileSize) +
                             " bytes can hold)");
        for (std::size_t j = 0; j < size; ++j) {
            std::size_t index = 0;
            scanner.scan_facet_vertex_index(index, j + 1, f);
            if (!in) return;
        }
        if (scanner.has_fcolors()) {
            unsigned char r, g, b;
            scanner.scan_color(r, g, b);
        }
    }
}

// ---- PLY ------------------------------------------------------------------------------

// Bytes of a PLY scalar type; 0 for names CGAL's reader does not know (it skips such a
// property entirely: no bytes are read for it).
static std::uint64_t plyTypeSize(const std::string& type) {
    if (type == "char" || type == "int8" || type == "uchar" || type == "uint8") return 1;
    if (type == "short" || type == "int16" || type == "ushort" || type == "uint16") return 2;
    if (type == "int" || type == "int32" || type == "uint" || type == "uint32" || type == "float" ||
        type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

static bool isPlyFloat(const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }
static bool isPlySigned(const std::string& t) {
    return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
}

struct PlyProperty {
    std::string name;
    std::string type;      // scalar type, or a list's item type
    std::string sizeType;  // a list's count type; empty for scalars
    bool read = true;      // false: CGAL creates no reader for it and skips it
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, LittleEndian, BigEndian };

// A list's count as CGAL's reader gets it: the count type read raw (binary) or as a number
// (ASCII), then converted to size_t (so a negative count is huge).
static bool readPlyListCount(std::istream& in, PlyFormat format, const std::string& type, std::uint64_t& count) {
    const std::uint64_t size = plyTypeSize(type);
    if (format == PlyFormat::Ascii) {
        long long v = 0;
        if (!(in >> v)) return false;
        count = isPlySigned(type) ? std::uint64_t(v) : std::uint64_t(v) & (size == 8 ? ~0ull : ((1ull << (8 * size)) - 1));
        return true;
    }
    unsigned char b[4] = {0, 0, 0, 0};
    if (!in.read(reinterpret_cast<char*>(b), std::streamsize(size))) return false;
    std::uint64_t u = 0;
    for (std::uint64_t i = 0; i < size; ++i) {
        const std::uint64_t byte = format == PlyFormat::LittleEndian ? b[i] : b[size - 1 - i];
        u |= byte << (8 * i);
    }
    if (isPlySigned(type) && (u >> (8 * size - 1)) != 0) u |= ~0ull << (8 * size);  // sign-extend
    count = u;
    return true;
}

// Walks the items the way CGAL's reader reads them and refuses a list whose count is more
// than the bytes left can hold: CGAL resizes its buffer to that count before reading it.
static void checkPlyData(std::ifstream& in, const std::string& path, std::uintmax_t fileSize, PlyFormat format,
                         const std::vector<PlyElement>& elements) {
    for (const PlyElement& e : elements)
        for (std::uint64_t item = 0; item < e.count; ++item)
            for (const PlyProperty& p : e.properties) {
                if (!p.read) continue;
                const std::uint64_t itemSize = plyTypeSize(p.type);
                if (p.sizeType.empty()) {
                    if (format == PlyFormat::Ascii) {
                        std::string token;
                        if (!(in >> token)) return;
                    } else if (!in.ignore(std::streamsize(itemSize))) {
                        return;
                    }
                    continue;
                }
                std::uint64_t count = 0;
                if (!readPlyListCount(in, format, p.sizeType, count)) return;
                const std::uintmax_t left = bytesAfter(in, fileSize);
                const std::uint64_t perValue = format == PlyFormat::Ascii ? 2 : itemSize;
                if (count > (left + 1) / perValue)
                    throw InputError("corrupt or unreadable ply file: " + path + " (" + e.name + " " +
                                     std::to_string(item) + " has a '" + p.name + "' list of " + std::to_string(count) +
                                     " values, more than the " + std::to_string(left) + " bytes left can hold)");
                if (format == PlyFormat::Ascii) {
                    std::string token;
                    for (std::uint64_t i = 0; i < count; ++i)
                        if (!(in >> token)) return;
                } else if (!in.ignore(std::streamsize(count * itemSize))) {
                    return;
                }
            }
}

// CGAL's polygon-soup reader takes a vertex's x, y, z as float or double and a halfedge's
// source and target as uint, and dereferences a null pointer for any other type.
static void checkPlyPropertyTypes(const std::string& path, const std::vector<PlyElement>& elements) {
    for (const PlyElement& e : elements)
        for (const PlyProperty& p : e.properties) {
            if (!p.read || !p.sizeType.empty()) continue;
            const bool vertex = (e.name == "vertex" || e.name == "vertices") && (p.name == "x" || p.name == "y" || p.name == "z");
            const bool halfedge = e.name == "halfedge" && (p.name == "source" || p.name == "target");
            if ((vertex && !isPlyFloat(p.type)) || (halfedge && p.type != "uint" && p.type != "uint32"))
                throw InputError("corrupt or unreadable ply file: " + path + " (" + e.name + " property '" + p.name +
                                 "' has type " + p.type + ", expected " + (vertex ? "float or double" : "uint") + ")");
        }
}

static bool cgalReadsList(const std::string& sizeType, const std::string& itemType) {
    return plyTypeSize(sizeType) != 0 && !isPlyFloat(sizeType) && plyTypeSize(itemType) != 0;
}

// The header is ASCII in every PLY variant; it is parsed here as CGAL's PLY_reader::init does.
void checkPlyHeader(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path, std::ios::binary);
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    std::string line;
    for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (n == 1 && keyword == "format") {
            std::string f;
            words >> f;
            format = f == "binary_little_endian" ? PlyFormat::LittleEndian
                     : f == "binary_big_endian"  ? PlyFormat::BigEndian
                                                  : PlyFormat::Ascii;
        } else if (keyword == "element") {
            PlyElement e;
            std::string count;
            if (!(words >> e.name >> count)) return;  // CGAL refuses it
            if (count[0] == '-')
                throw InputError("corrupt or unreadable ply file: " + path + " (element '" + e.name +
                                 "' has a negative count " + count + ")");
            char* end = nullptr;
            errno = 0;
            e.count = std::strtoull(count.c_str(), &end, 10);
            if (end == count.c_str()) return;
            if (errno == ERANGE) e.count = std::numeric_limits<std::uint64_t>::max();
            elements.push_back(e);
        } else if (keyword == "property") {
            // CGAL indexes its element list with back(): a property before any element crashes it.
            if (elements.empty())
                throw InputError("corrupt or unreadable ply file: " + path + " (a property before any element)");
            PlyProperty p;
            if (!(words >> p.type >> p.name)) return;
            if (p.type == "list") {
                p.sizeType = p.name;
                if (!(words >> p.type >> p.name)) return;
                p.read = cgalReadsList(p.sizeType, p.type);
            } else {
                p.read = plyTypeSize(p.type) != 0;
            }
            elements.back().properties.push_back(p);
        } else if (keyword == "end_header") {
            const std::uintmax_t available = bytesAfter(in, fileSize);
            const bool binary = format != PlyFormat::Ascii;
            // Doubles: counts up to 2^64 times item sizes must not wrap; a bound needs no exactness.
            double needed = 0;
            for (const PlyElement& e : elements) {
                // Per item: each value read is binary bytes, or one character and a separator.
                std::uint64_t perItem = 0;
                for (const PlyProperty& p : e.properties)
                    if (p.read) perItem += binary ? plyTypeSize(p.sizeType.empty() ? p.type : p.sizeType) : 2;
                needed += double(e.count) * double(std::max<std::uint64_t>(perItem, 1));
                if (needed > double(available) + (binary ? 0 : 1))
                    throw InputError("corrupt or unreadable ply file: " + path + " (element '" + e.name +
                                     "' declares " + std::to_string(e.count) + " items, more than the " +
                                     std::to_string(available) + " bytes after the header can hold)");
            }
            checkPlyPropertyTypes(path, elements);
            checkPlyData(in, path, fileSize, format, elements);
            return;
        }
    }
}

}  // namespace medialoop
