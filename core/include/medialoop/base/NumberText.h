#pragma once
// Text output of numbers as the shortest text that reads back to the same double
// (std::to_chars), several times faster than a stream at 17 digits: the sphere and soup files
// of a large run hold millions of them.
#include <charconv>
#include <string>

namespace medialoop {

struct NumberText {
    std::string text;
    NumberText& operator<<(double x) {
        char buf[32];
        text.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
        return *this;
    }
    NumberText& operator<<(long long x) {
        char buf[24];
        text.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
        return *this;
    }
    NumberText& operator<<(int x) { return *this << static_cast<long long>(x); }
    NumberText& operator<<(std::size_t x) { return *this << static_cast<long long>(x); }
    NumberText& operator<<(char c) {
        text.push_back(c);
        return *this;
    }
    NumberText& operator<<(const char* s) {
        text.append(s);
        return *this;
    }
    NumberText& operator<<(const std::string& s) {
        text.append(s);
        return *this;
    }
    // X with DIGITS significant digits (colours and other values that need no round trip).
    NumberText& rounded(double x, int digits) {
        char buf[32];
        text.append(buf, std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, digits).ptr);
        return *this;
    }
};

}  // namespace medialoop
