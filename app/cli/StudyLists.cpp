#include "StudyLists.h"
#include "medialoop/base/Errors.h"

#include <sstream>

namespace medialoop::cli {
namespace {

int parseInt(const std::string& item, const char* flag) {
    std::size_t used = 0;
    int x = 0;
    try {
        x = std::stoi(item, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (item.empty() || used != item.size())
        throw InputError(std::string(flag) + ": '" + item + "' is not an integer");
    return x;
}

}  // namespace

std::vector<int> parseIncreasingList(const std::string& text, const char* flag, const IntRange& range,
                                     std::size_t minCount) {
    std::vector<int> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        if (item.empty()) continue;
        const std::size_t dots = item.find("..");
        if (dots != std::string::npos) {
            const int lo = parseInt(item.substr(0, dots), flag), hi = parseInt(item.substr(dots + 2), flag);
            if (hi < lo) throw InputError(std::string(flag) + ": empty range '" + item + "'");
            for (int x = lo; x <= hi; ++x) out.push_back(x);
        } else {
            out.push_back(parseInt(item, flag));
        }
    }
    if (out.empty()) throw InputError(std::string(flag) + ": no value given");
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!range.contains(out[i]))
            throw InputError(std::string(flag) + ": " + range.what + " must be in [" + std::to_string(range.lo) + ", " +
                             std::to_string(range.hi) + "], got " + std::to_string(out[i]));
        if (i > 0 && out[i] <= out[i - 1])
            throw InputError(std::string(flag) + ": values must be strictly increasing, got " +
                             std::to_string(out[i - 1]) + " then " + std::to_string(out[i]));
    }
    if (out.size() < minCount)
        throw InputError(std::string(flag) + ": need at least " + std::to_string(minCount) + " values, got " +
                         std::to_string(out.size()));
    return out;
}

std::vector<MedialMethod> parseMethodList(const std::string& text) {
    std::vector<MedialMethod> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty()) out.push_back(parseMedialMethod(item));
    if (out.empty()) throw InputError("--methods: no method given");
    return out;
}

}  // namespace medialoop::cli
