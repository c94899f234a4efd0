#pragma once
// The studies' parameter lists: "2,4,8,12,16" or a range "3..15", every item in a parameter's
// range and strictly increasing; checked before anything is computed or written.
#include "medialoop/base/Parameters.h"
#include "medialoop/pipeline/Pipeline.h"

#include <string>
#include <vector>

namespace medialoop::cli {

// Throws InputError naming FLAG for an empty list, a non-integer, a value out of RANGE, or a
// list that is not strictly increasing; fewer than MIN_COUNT items is an error too.
std::vector<int> parseIncreasingList(const std::string& text, const char* flag, const IntRange& range,
                                     std::size_t minCount = 1);

// "smooth,poles,shrinking-points": the methods of a study's --methods, in the given order;
// throws InputError for an unknown name or an empty list.
std::vector<MedialMethod> parseMethodList(const std::string& text);

}  // namespace medialoop::cli
