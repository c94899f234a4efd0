#pragma once
// The picked foot point as a place on the limit surface (patch, u, v and its point), so that
// a rerun with another foot tessellation (another level l, singular rings, mesh reload) keeps
// the pick where it was on the surface instead of at the same vertex index elsewhere.
#include "medialoop/surface/Tessellation.h"
#include "medialoop/surface/TessellationLocator.h"

namespace explorer {

struct PickAnchor {
    int patch = -1;  // -1: nothing picked
    double u = 0, v = 0;
    medialoop::Vec3 point = medialoop::Vec3::Zero();
    bool valid() const { return patch >= 0; }
};

// The anchor of vertex V of T; invalid if V is not a vertex.
PickAnchor anchorOf(const medialoop::Tessellation& t, int v);

// The vertex of T at A: the one evaluated at the same (patch, u, v) when T has it, else the
// vertex nearest to A's point (LOC: T's locator). -1 if A is invalid or T empty.
int vertexAt(const medialoop::Tessellation& t, const medialoop::TessellationLocator& loc, const PickAnchor& a);

}  // namespace explorer
