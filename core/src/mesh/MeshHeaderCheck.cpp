#include "mesh/MeshHeaderCheck.h"
#include "medialoop/base/Errors.h"

#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/io.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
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
static std::string formatCount(double n) {
    std::ostringstream o;
    o.precision(17);
    o << n;
    return o.str();
}

static std::string headerCount(std::size_t n) {
    return n > std::size_t(std::numeric_limits<std::int32_t>::max()) ? std::to_string(std::int32_t(std::uint32_t(n)))
                                                                     : std::to_string(n);
}

static std::string offError(const std::string& path, const std::string& what) {
    return "corrupt or unreadable off file: " + path + " (" + what + ")";
}

// A face of N vertices needs N indices of at least 2 bytes each (4 in binary).
static void checkOffFaceSize(const std::string& path, std::uintmax_t fileSize, std::size_t face, double size) {
    if (size < 0) throw InputError(offError(path, "face " + std::to_string(face) + " has a negative vertex count"));
    if (size > double(fileSize / 2))
        throw InputError(offError(path, "face " + std::to_string(face) + " declares " + formatCount(size) +
                                            " vertices, more than the file's " + std::to_string(fileSize) +
                                            " bytes can hold"));
}

// Binary OFF: the reads of CGAL::IO::internal::read_OFF, without the storage (binary files
// never get CGAL's per-line colour entries).
static void checkOffBinaryFaces(CGAL::File_scanner_OFF& scanner, std::istream& in, const std::string& path,
                                std::uintmax_t fileSize, std::size_t vertices, std::size_t faces) {
    for (std::size_t i = 0; i < vertices; ++i) {
        double x, y, z, w;
        scanner.scan_vertex(x, y, z, w);
        if (scanner.has_normals()) scanner.scan_normal(x, y, z);
        if (!in.good()) return;
    }
    for (std::size_t f = 0; f < faces; ++f) {
        std::size_t size = std::size_t(-1);
        scanner.scan_facet(size, f);
        // At the end of the file CGAL's reader goes on with the uninitialised size it read.
        if (!in.good()) throw InputError(offError(path, "the file ends in face " + std::to_string(f)));
        checkOffFaceSize(path, fileSize, f, double(std::int32_t(std::uint32_t(size))));
        for (std::size_t j = 0; j < size; ++j) {
            std::size_t index = 0;
            scanner.scan_facet_vertex_index(index, j + 1, f);
            if (!in) return;
        }
    }
}

// The numbers on one element line as CGAL's scanner reads them: comments skipped, the line
// up to '#'.
// The first word that is not a number stays in NOTANUMBER (empty if none), so that a "nan"
// is named as such rather than counted as a missing coordinate.
static std::vector<double> offLineNumbers(std::istream& in, std::string* notANumber = nullptr) {
    in >> CGAL::skip_comment_OFF;
    std::string line;
    std::getline(in, line);
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::vector<double> numbers;
    for (double d; words >> CGAL::IO::iformat(d);) numbers.push_back(d);
    if (notANumber) {
        // The word itself (the failed read may have taken its sign): the first after the numbers.
        std::istringstream again(line);
        std::string word;
        for (std::size_t i = 0; i <= numbers.size() && again >> word; ++i)
            if (i == numbers.size()) *notANumber = word.substr(0, 24);
    }
    return numbers;
}

// CGAL takes 1 extra number as a colour index and reads 3 otherwise, once any earlier element
// had a colour even for an element without one: 2 extra numbers, or none after a coloured
// element, make it read past the line's numbers. A colour index is clamped above but not
// below, so a negative one reads before CGAL's colour table.
static void checkColourEntries(const std::string& path, const char* what, std::size_t index,
                               const std::vector<double>& numbers, std::size_t firstExtra, bool colouredBefore) {
    const std::size_t extra = numbers.size() - firstExtra;
    // (An index beyond int converts to a negative one.)
    if (extra == 1 && !(numbers[firstExtra] >= 0 && numbers[firstExtra] < 2147483647.0))
        throw InputError(offError(path, std::string(what) + " " + std::to_string(index) +
                                            " has a colour index outside [0, 2^31)"));
    if (extra == 2)
        throw InputError(offError(path, std::string(what) + " " + std::to_string(index) +
                                            " has 2 colour entries (0, 1, 3 or 4)"));
    if (extra == 0 && colouredBefore)
        throw InputError(offError(path, std::string(what) + " " + std::to_string(index) +
                                            " has no colour after coloured ones"));
}

// ASCII OFF, line by line as CGAL's scanner reads it. Its colour parsing indexes the line's
// numbers without bounds checks: the numbers after the coordinates (and normals, texture)
// are taken as 1 or 3 colour entries, so a line that is too short or has 2 extra numbers
// makes it read past the end; such lines are refused.
static void checkOffAsciiLines(const CGAL::File_scanner_OFF& scanner, std::istream& in, const std::string& path,
                               std::uintmax_t fileSize, std::size_t vertices, std::size_t faces) {
    const std::size_t h = scanner.is_homogeneous() ? 1 : 0;
    const std::size_t perVertex = (3 + h) + (scanner.has_normals() ? 3 + h : 0) + (scanner.has_textures() ? 2 + h : 0);
    bool vertexColoured = false, faceColoured = false;  // CGAL's flags: once set, set for good
    for (std::size_t i = 0; i < vertices; ++i) {
        std::string notANumber;
        const std::vector<double> numbers = offLineNumbers(in, &notANumber);
        const std::size_t n = numbers.size();
        // CGAL reads a coloured vertex's colour even from a line it could not read.
        if (in.fail()) throw InputError(offError(path, "the file ends in vertex " + std::to_string(i)));
        if (n < perVertex && !notANumber.empty())
            throw InputError(offError(path, "vertex " + std::to_string(i) + " has '" + notANumber +
                                                "' where a coordinate should be: coordinates must be finite numbers"));
        if (n < perVertex)
            throw InputError(offError(path, "vertex " + std::to_string(i) + " has " + std::to_string(n) +
                                                " numbers, fewer than " + std::to_string(perVertex)));
        if (scanner.has_colors()) {
            checkColourEntries(path, "vertex", i, numbers, perVertex, vertexColoured);
            vertexColoured = vertexColoured || n > perVertex;
        }
    }
    for (std::size_t f = 0; f < faces; ++f) {
        const std::vector<double> numbers = offLineNumbers(in);
        if (numbers.empty()) throw InputError(offError(path, "face " + std::to_string(f) + " is missing or unreadable"));
        checkOffFaceSize(path, fileSize, f, numbers[0]);
        const std::size_t size = std::size_t(numbers[0]);
        if (numbers.size() < size + 1) return;  // CGAL stops at the missing index
        if (scanner.has_colors()) {
            checkColourEntries(path, "face", f, numbers, size + 1, faceColoured);
            faceColoured = faceColoured || numbers.size() > size + 1;
        }
    }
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

    if (scanner.binary()) checkOffBinaryFaces(scanner, in, path, fileSize, vertices, faces);
    else checkOffAsciiLines(scanner, in, path, fileSize, vertices, faces);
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
// One ASCII value read as CGAL's PLY_read_number::read_ascii reads it for TYPE (chars through
// short, the others directly), returned as the size_t CGAL would convert it to; false if the
// read fails. Reading by type matters: "-0.5" is one float but "-0" and ".5" for an integer.
template <typename Read, typename Stored = Read>
static bool readAscii(std::istream& in, std::uint64_t& value) {
    Read v{};
    if (!(in >> v)) return false;
    value = std::uint64_t(std::size_t(static_cast<Stored>(v)));
    return true;
}

static bool readPlyAsciiValue(std::istream& in, const std::string& t, std::uint64_t& value) {
    if (t == "char" || t == "int8") return readAscii<short, std::int8_t>(in, value);
    if (t == "uchar" || t == "uint8") return readAscii<unsigned short, std::uint8_t>(in, value);
    if (t == "short" || t == "int16") return readAscii<std::int16_t>(in, value);
    if (t == "ushort" || t == "uint16") return readAscii<std::uint16_t>(in, value);
    if (t == "int" || t == "int32") return readAscii<std::int32_t>(in, value);
    if (t == "uint" || t == "uint32") return readAscii<std::uint32_t>(in, value);
    double d;
    if (t == "float" || t == "float32") {
        float f;
        if (!(in >> CGAL::IO::iformat(f))) return false;
        d = f;
    } else if (!(in >> CGAL::IO::iformat(d))) {
        return false;
    }
    value = 0;
    return true;
}

// A list's count as CGAL's reader gets it: the count type read raw (binary) or as a number
// (ASCII), then converted to size_t (so a negative count is huge).
static bool readPlyListCount(std::istream& in, PlyFormat format, const std::string& type, std::uint64_t& count) {
    if (format == PlyFormat::Ascii) return readPlyAsciiValue(in, type, count);
    const std::uint64_t size = plyTypeSize(type);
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
// A read that fails here fails in CGAL too, but there a list count read from a failed stream
// is uninitialised and the list is resized to it first: refuse.
static void checkPlyData(std::ifstream& in, const std::string& path, std::uintmax_t fileSize, PlyFormat format,
                         const std::vector<PlyElement>& elements) {
    for (const PlyElement& e : elements)
        for (std::uint64_t item = 0; item < e.count; ++item)
            for (const PlyProperty& p : e.properties) {
                if (!p.read) continue;
                const auto cutOff = [&] {
                    return InputError("corrupt or unreadable ply file: " + path + " (" + e.name + " " +
                                      std::to_string(item) + " of " + std::to_string(e.count) +
                                      " is cut off or unreadable at '" + p.name + "')");
                };
                const std::uint64_t itemSize = plyTypeSize(p.type);
                std::uint64_t value = 0;
                if (p.sizeType.empty()) {
                    if (format == PlyFormat::Ascii ? !readPlyAsciiValue(in, p.type, value)
                                                   : !in.ignore(std::streamsize(itemSize)) || in.eof())
                        throw cutOff();
                    continue;
                }
                std::uint64_t count = 0;
                if (!readPlyListCount(in, format, p.sizeType, count)) throw cutOff();
                const std::uintmax_t left = bytesAfter(in, fileSize);
                const std::uint64_t perValue = format == PlyFormat::Ascii ? 2 : itemSize;
                if (count > (left + 1) / perValue)
                    throw InputError("corrupt or unreadable ply file: " + path + " (" + e.name + " " +
                                     std::to_string(item) + " has a '" + p.name + "' list of " + std::to_string(count) +
                                     " values, more than the " + std::to_string(left) + " bytes left can hold)");
                if (format == PlyFormat::Ascii) {
                    for (std::uint64_t i = 0; i < count; ++i)
                        if (!readPlyAsciiValue(in, p.type, value)) throw cutOff();
                } else if (count > 0 && (!in.ignore(std::streamsize(count * itemSize)) || in.eof())) {
                    throw cutOff();
                }
            }
}

// CGAL's polygon-soup reader looks a property up by name (the first reader of that name) and
// casts it to the type it expects; a failed cast is dereferenced. It expects a vertex's x, y, z
// as float or double scalars, a halfedge's source and target as uint scalars, and, once it
// has decided an element has colours, its red/green/blue (or r/g/b) as uchar scalars.
static const PlyProperty* firstReadProperty(const PlyElement& e, const std::string& name) {
    for (const PlyProperty& p : e.properties)
        if (p.read && p.name == name) return &p;
    return nullptr;
}

static bool isScalarOf(const PlyProperty* p, std::initializer_list<const char*> types) {
    if (!p || !p->sizeType.empty()) return false;
    for (const char* t : types)
        if (p->type == t) return true;
    return false;
}

static void refuseType(const std::string& path, const PlyElement& e, const PlyProperty& p, const char* expected) {
    const std::string type = p.sizeType.empty() ? p.type : "list " + p.sizeType + " " + p.type;
    throw InputError("corrupt or unreadable ply file: " + path + " (" + e.name + " property '" + p.name +
                     "' has type " + type + ", expected " + expected + ")");
}

static void checkPlyPropertyTypes(const std::string& path, const std::vector<PlyElement>& elements) {
    for (const PlyElement& e : elements) {
        const bool vertex = e.name == "vertex" || e.name == "vertices";
        const bool face = e.name == "face" || e.name == "faces";
        if (vertex)
            for (const char* name : {"x", "y", "z"})
                if (const PlyProperty* p = firstReadProperty(e, name))
                    if (!isScalarOf(p, {"float", "float32", "double", "float64"})) refuseType(path, e, *p, "float or double");
        if (e.name == "halfedge")
            for (const char* name : {"source", "target"})
                if (const PlyProperty* p = firstReadProperty(e, name))
                    if (!isScalarOf(p, {"uint", "uint32"})) refuseType(path, e, *p, "uint");
        if (vertex || face) {
            const auto uchar = [&](const char* name) { return isScalarOf(firstReadProperty(e, name), {"uchar", "uint8"}); };
            const bool coloured = (uchar("red") || uchar("r")) && (uchar("green") || uchar("g")) && (uchar("blue") || uchar("b"));
            if (!coloured) continue;
            static const char* const longNames[] = {"red", "green", "blue"};
            static const char* const shortNames[] = {"r", "g", "b"};
            for (const char* name : uchar("red") ? longNames : shortNames)
                if (const PlyProperty* p = firstReadProperty(e, name))
                    if (!uchar(name)) refuseType(path, e, *p, "uchar (the other colour channels are uchar)");
        }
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
    for (int n = 0; std::getline(in, line); ++n) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (n == 1) {
            // CGAL takes the second line's second word as the format, whatever its first word is.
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
    // CGAL takes a header without end_header as complete and reads elements from the ended
    // stream (uninitialised list counts).
    throw InputError("corrupt or unreadable ply file: " + path + " (no end_header line)");
}

std::string objVertexProblem(const std::string& path) {
    std::ifstream in(path);
    std::size_t vertex = 0;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line.substr(0, line.find('#')));
        std::string tag;
        if (!(words >> tag) || tag != "v") continue;
        ++vertex;
        for (int i = 0; i < 3; ++i) {
            std::string word;
            if (!(words >> word)) return "vertex " + std::to_string(vertex) + " has fewer than 3 coordinates";
            std::istringstream number(word);
            double d;
            if (!(number >> d) || !number.eof())
                return "vertex " + std::to_string(vertex) + " has '" + word.substr(0, 24) +
                       "' where a coordinate should be: coordinates must be finite numbers";
        }
    }
    return {};
}

}  // namespace medialoop
