#pragma once
// JSON from files a user hands the tools (batch jobs, cameras): parsed with a nesting limit,
// because nlohmann's dump() and destructor recurse once per level (200,000 nested arrays
// overflowed the stack while building the error message), and echoed briefly in messages.
#include <nlohmann/json.hpp>

#include <string>

namespace medialoop::cli {

inline constexpr int kMaxJsonDepth = 64;

// WHAT names the file in the InputError thrown for text that is not JSON or nests deeper
// than kMaxJsonDepth.
nlohmann::json parseUntrustedJson(const std::string& text, const std::string& what);

// At most 60 characters of VALUE's JSON text, "..." where cut: for one-line messages.
std::string brief(const nlohmann::json& value);

}  // namespace medialoop::cli
