#include "mesh/MeshHeaderCheck.h"
#include "medialoop/base/Errors.h"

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

// Skips blanks and '#' comments to end of line, as CGAL's skip_comment_OFF does.
static void skipBlanksAndComments(std::istream& in) {
    for (int c = in.peek(); c != EOF; c = in.peek()) {
        if (c == '#')
            in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
        else if (std::isspace(c))
            in.get();
        else
            return;
    }
}

static bool readBigEndianInt32(std::istream& in, std::int64_t& value) {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
    const std::uint32_t u = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
                            (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
    value = std::int32_t(u);
    return true;
}

// The keyword grammar of CGAL's File_header_OFF: [ST][C][N][4][n]OFF or ...SKEL.
struct OffKeyword {
    bool valid = false, homogeneous = false, dimensional = false, skel = false;
};

static OffKeyword parseOffKeyword(const std::string& k) {
    OffKeyword kw;
    std::size_t j = 0;
    if (k.compare(j, 2, "ST") == 0) j += 2;
    if (j < k.size() && k[j] == 'C') ++j;
    if (j < k.size() && k[j] == 'N') ++j;
    if (j < k.size() && k[j] == '4') kw.homogeneous = true, ++j;
    if (j < k.size() && k[j] == 'n') kw.dimensional = true, ++j;
    const std::string rest = k.substr(j);
    kw.skel = rest == "SKEL";
    kw.valid = rest == "OFF" || kw.skel;
    return kw;
}

void checkOffHeader(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path, std::ios::binary);
    char c = 0;
    while ((in >> c) && c == '#') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    if (!in) return;
    std::string keyword(1, c);
    while (keyword.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c))) keyword += c;
    const OffKeyword kw = parseOffKeyword(keyword);
    if (!kw.valid) return;  // CGAL refuses it itself

    skipBlanksAndComments(in);
    bool binary = false;
    if (!std::isdigit(in.peek())) {
        std::string word;
        while (word.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c))) word += c;
        if (word != "BINARY") return;
        binary = true;
        if (c != '\n') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }

    // Counts: [dimension] vertices facets [edges]; CGAL reads int32 (binary) or int (ASCII).
    const int numbers = (kw.dimensional ? 1 : 0) + 2;
    std::vector<std::int64_t> counts(numbers);
    for (std::int64_t& n : counts) {
        if (binary ? !readBigEndianInt32(in, n) : !(in >> n)) return;
        if (!binary && (n > std::numeric_limits<int>::max() || n < std::numeric_limits<int>::min())) return;
    }
    if (!kw.skel) {  // the edge count, ignored, but it is part of the header
        std::int64_t edges = 0;
        if (binary ? !readBigEndianInt32(in, edges) : !(in >> edges)) return;
    }
    const std::int64_t vertices = counts[numbers - 2], faces = counts[numbers - 1];
    if (vertices < 0 || faces < 0)
        throw InputError("corrupt or unreadable off file: " + path + " (negative " +
                         (vertices < 0 ? "vertex" : "face") + " count " +
                         std::to_string(vertices < 0 ? vertices : faces) + " in the header)");

    // Lower bounds per element: a coordinate or a face's size is a 4-byte binary number, or
    // in ASCII at least one character and a separator.
    const std::uint64_t coordinates = kw.homogeneous ? 4 : 3;
    const std::uint64_t perNumber = binary ? 4 : 2;
    const std::uint64_t needed = std::uint64_t(vertices) * coordinates * perNumber + std::uint64_t(faces) * perNumber;
    const std::uintmax_t available = bytesAfter(in, fileSize) + (binary ? 0 : 1);  // last separator may be EOF
    if (needed > available)
        throw InputError("corrupt or unreadable off file: " + path + " (header declares " + std::to_string(vertices) +
                         " vertices and " + std::to_string(faces) + " faces, more than the " +
                         std::to_string(bytesAfter(in, fileSize)) + " bytes after it can hold)");
}

// ---- PLY ------------------------------------------------------------------------------

// Bytes of a PLY scalar type in a binary file; 0 for names CGAL does not read either.
static std::uint64_t plyTypeSize(const std::string& type) {
    if (type == "char" || type == "int8" || type == "uchar" || type == "uint8") return 1;
    if (type == "short" || type == "int16" || type == "ushort" || type == "uint16") return 2;
    if (type == "int" || type == "int32" || type == "uint" || type == "uint32" || type == "float" ||
        type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t minBytes = 0;  // per item
};

// The header is ASCII in every PLY variant, so this reads lines up to end_header only.
void checkPlyHeader(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path, std::ios::binary);
    bool binary = false;
    std::vector<PlyElement> elements;
    std::string line;
    for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (n == 1 && keyword == "format") {
            std::string format;
            words >> format;
            binary = format == "binary_little_endian" || format == "binary_big_endian";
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
            if (elements.empty())
                throw InputError("corrupt or unreadable ply file: " + path + " (a property before any element)");
            std::string type, sizeType;
            words >> type;
            if (type == "list") words >> sizeType;
            // ASCII: one character and a separator per value (a list at least its size).
            elements.back().minBytes += binary ? plyTypeSize(type == "list" ? sizeType : type) : 2;
        } else if (keyword == "end_header") {
            const std::uintmax_t available = bytesAfter(in, fileSize);
            // Doubles: counts up to 2^64 times item sizes must not wrap; a bound needs no exactness.
            double needed = 0;
            for (const PlyElement& e : elements) {
                needed += double(e.count) * double(std::max<std::uint64_t>(e.minBytes, 1));
                if (needed > double(available) + (binary ? 0 : 1))
                    throw InputError("corrupt or unreadable ply file: " + path + " (element '" + e.name +
                                     "' declares " + std::to_string(e.count) + " items, more than the " +
                                     std::to_string(available) + " bytes after the header can hold)");
            }
            return;
        }
    }
}

}  // namespace medialoop
