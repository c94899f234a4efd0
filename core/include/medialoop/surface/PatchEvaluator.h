#pragma once
// The interface between the limit surface and whatever evaluates it (seed ch. 4.2): today
// OpenSubdiv's Bfr (Gregory end caps at extraordinary vertices); an exact, Gregory-free Loop
// evaluator fits behind the same three calls. LimitSurface owns one and adds what does not
// depend on the evaluator (corner valences, the diameter).
#include "medialoop/base/TriMesh.h"

#include <array>
#include <vector>

namespace medialoop {

// Position, first and second partial derivatives at one (u, v) of a patch.
struct SurfacePoint {
    Vec3 p, du, dv, duu, duv, dvv;
    // Unit outward normal (du x dv normalised); zero if the tangent plane degenerates.
    Vec3 normal() const;
};

struct PatchInfo {
    bool regular = true;                // exact quartic box spline (12-point stencil)
    std::array<int, 3> cornerVertex{};  // control-vertex index of the face's corners
    std::array<int, 3> cornerValence{};
    std::array<bool, 3> cornerExtraordinary{};  // valence != 6: a Gregory end cap sits there
    std::vector<int> controlVertices;           // control-mesh vertices the patch depends on
    // The evaluator's patch points (control + refined points); the patch lies in their convex hull.
    std::vector<Vec3> patchPoints;
    bool touchesExtraordinary() const {
        return cornerExtraordinary[0] || cornerExtraordinary[1] || cornerExtraordinary[2];
    }
};

class PatchEvaluator {
public:
    virtual ~PatchEvaluator() = default;
    // Builds patch K and fills INFO's regular flag, control vertices and patch points; INFO's
    // corner fields are already set. Called once per patch, concurrently for distinct K. INFO
    // stays in place as long as the evaluator lives, so the evaluator may keep pointers into it.
    virtual void preparePatch(int k, PatchInfo& info) = 0;
    // (u, v) in T = {u, v >= 0, u + v <= 1}; thread-safe after every patch is prepared.
    virtual SurfacePoint evaluate(int patch, double u, double v) const = 0;
    virtual Vec3 position(int patch, double u, double v) const = 0;
};

}  // namespace medialoop
