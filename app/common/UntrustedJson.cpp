#include "UntrustedJson.h"

#include "medialoop/base/Errors.h"

namespace medialoop::cli {

nlohmann::json parseUntrustedJson(const std::string& text, const std::string& what) {
    bool tooDeep = false;
    // The callback sees every value's depth before it is stored; discarding the ones below
    // the limit keeps the tree shallow, and the flag turns it into an error after parsing.
    const nlohmann::json::parser_callback_t limit = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMaxJsonDepth) tooDeep = true;
        return !tooDeep;
    };
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text, limit);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(what + " is not JSON: " + e.what());
    }
    if (tooDeep) throw InputError(what + " nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return j;
}

std::string brief(const nlohmann::json& value) {
    std::string s = value.dump();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

}  // namespace medialoop::cli
