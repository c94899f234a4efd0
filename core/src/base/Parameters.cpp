#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"

#include <cstdio>

namespace medialoop {

void checkRange(const IntRange& r, int value) {
    if (!r.contains(value))
        throw InputError(std::string(r.what) + " must be in [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) +
                         "], got " + std::to_string(value));
}

bool validEps(double eps) { return eps > 0 && eps <= 1; }

void checkEps(double eps) {
    if (!validEps(eps)) throw InputError("eps must be in (0, 1], got " + formatNumber(eps));
}

std::string formatNumber(double x) {
    char buf[32];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, x);
        double back = 0;
        if (std::sscanf(buf, "%lf", &back) == 1 && back == x) break;
    }
    return buf;
}

}  // namespace medialoop
