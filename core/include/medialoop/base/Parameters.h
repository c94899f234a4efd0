#pragma once
// The one definition of each pipeline parameter's valid range (the seed's names: l, l', m,
// eps, Bfr's approximation level). Core checks values with these; the CLI and the explorer
// use the same bounds in their option validators so that their messages name the flag.
#include <string>

namespace medialoop {

struct IntRange {
    const char* what;  // what the value is, for messages ("foot-point level l")
    int lo, hi;
    bool contains(int x) const { return x >= lo && x <= hi; }
};

inline constexpr IntRange kFootLevel{"foot-point tessellation level l", 1, 128};
inline constexpr IntRange kStartLevel{"start-value tessellation level l'", 1, 256};
inline constexpr IntRange kTessellationLevel{"tessellation level", 1, 512};
inline constexpr IntRange kTolExp{"tolerance exponent m", 1, 15};
inline constexpr IntRange kApproxLevel{"Bfr approximation level", 1, 10};
inline constexpr IntRange kSingularRings{"number of foot-point rings toward singular EVs", 0, 20};
inline constexpr IntRange kRefineTimes{"number of Loop refinement steps", 0, 6};
inline constexpr IntRange kMedialMeshSpheres{"number of medial-mesh spheres (0: not simplified)", 0, 1 << 30};
inline constexpr IntRange kDecimateFaces{"target face count", 4, 1 << 30};

// Throws InputError "<what> must be in [lo, hi], got X".
void checkRange(const IntRange& r, int value);

// eps in (0, 1] (seed ch. 3.4); throws InputError otherwise.
bool validEps(double eps);
void checkEps(double eps);

// Shortest text that reads back as X (e.g. "0.5", "1e+300"), for messages.
std::string formatNumber(double x);

}  // namespace medialoop
