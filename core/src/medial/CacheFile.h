#pragma once
// Internal: the byte layer of the on-disk caches (MedialAxisCache, LfsRefinementCache). An
// entry is a byte string ending in its FNV-1a checksum, written atomically; fields are packed
// one by one so that padding never enters a file or a checksum. A checksum proves only that
// an entry is whole: every reader still checks what the values mean.
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace medialoop::cache {

struct Fnv1a {
    std::uint64_t h = 1469598103934665603ull;
    void add(const void* data, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    template <class T> void add(const T& v) { add(&v, sizeof v); }
};

class ByteWriter {
public:
    template <class T> void put(const T& v) { put(&v, sizeof v); }
    void put(const void* data, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(data);
        bytes_.insert(bytes_.end(), b, b + n);
    }
    std::vector<unsigned char>& bytes() { return bytes_; }
private:
    std::vector<unsigned char> bytes_;
};

// Reads fields in order; any read past the end makes ok() false (and reads zeros).
class ByteReader {
public:
    explicit ByteReader(const std::vector<unsigned char>& bytes) : bytes_(bytes) {}
    template <class T> T get() {
        T v{};
        if (at_ + sizeof v > bytes_.size()) ok_ = false;
        else std::memcpy(&v, bytes_.data() + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    // Whether COUNT more items of SIZE bytes each fit in what is left (no allocation before).
    bool fits(std::uint64_t count, std::size_t size) const {
        return at_ <= bytes_.size() && count <= (bytes_.size() - at_) / size;
    }
    bool ok() const { return ok_; }
    bool atEnd() const { return ok_ && at_ == bytes_.size(); }
private:
    const std::vector<unsigned char>& bytes_;
    std::size_t at_ = 0;
    bool ok_ = true;
};

// BYTES with their checksum appended, written atomically to PATH (failures ignored: a cache
// is an optimisation). Also removes the temporaries of dead writers in PATH's folder.
void writeEntry(const std::string& path, std::vector<unsigned char> bytes);

// The entry at PATH without its checksum; nullopt if it is not a regular file, is larger than
// MAX_BYTES, or its checksum does not match.
std::optional<std::vector<unsigned char>> readEntry(const std::string& path, std::uint64_t maxBytes);

}  // namespace medialoop::cache
