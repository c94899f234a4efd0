#include "surface/ExactLoopEvaluator.h"
#include "medialoop/base/Errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

namespace medialoop {
namespace {

// ---------------------------------------------------------------------------------------
// Loop's rules, as OpenSubdiv's Sdc uses them.

double loopBeta(int n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * M_PI / n);
    return (5.0 / 8.0 - c * c) / n;
}

// Weight of each 1-ring neighbour in the limit-point mask; the vertex keeps 1 - n w.
double limitRingWeight(int n) { return 1.0 / (n + 3.0 / (8.0 * loopBeta(n))); }

// The double subdominant eigenvalue of the subdivision matrix around a vertex of valence N:
// the factor by which the tangent masks shrink per step.
double subdominantEigenvalue(int n) { return 3.0 / 8.0 + 0.25 * std::cos(2.0 * M_PI / n); }

// ---------------------------------------------------------------------------------------
// Quartic box spline (the regular Loop patch) in Stam's 12-point order. With the patch
// corners U, V, W at (0,0), (1,0), (0,1), the points are, as lattice positions:
//   0: 2U-W   1: 2U-V   2: U+V-W   3: U   4: U+W-V   5: 2V-W
//   6: V      7: W      8: 2W-V    9: 2V-U  10: V+W-U  11: 2W-U
// Stam's basis is written in the barycentric (u, v, w) of U, V, W; expanding u = 1 - s - t,
// v = s, w = t once gives plain monomials in (s, t), whose derivatives are trivial.

constexpr int kNumMonomials = 15;  // s^i t^j, i + j <= 4

int monomialIndex(int i, int j) {
    // Ordered by total degree, then by the power of t.
    const int d = i + j;
    return d * (d + 1) / 2 + j;
}

struct BoxBasis {
    double coeff[12][kNumMonomials] = {};
    int power[kNumMonomials][2] = {};
    BoxBasis() {
        struct Term {
            int c, a, b, w;
        };
        // (coefficient, power of u, of v, of w), common factor 1/12.
        const std::vector<std::vector<Term>> terms = {
            /* 0*/ {{1, 4, 0, 0}, {2, 3, 1, 0}},
            /* 1*/ {{1, 4, 0, 0}, {2, 3, 0, 1}},
            /* 2*/
            {{1, 4, 0, 0}, {2, 3, 0, 1}, {6, 3, 1, 0}, {6, 2, 1, 1}, {12, 2, 2, 0}, {1, 0, 4, 0}, {2, 0, 3, 1},
             {6, 1, 3, 0}, {6, 1, 2, 1}},
            /* 3*/
            {{1, 0, 4, 0}, {6, 0, 3, 1}, {8, 1, 3, 0}, {36, 1, 2, 1}, {24, 2, 2, 0}, {24, 3, 1, 0}, {1, 0, 0, 4},
             {6, 0, 1, 3}, {8, 1, 0, 3}, {36, 1, 1, 2}, {24, 2, 0, 2}, {24, 3, 0, 1}, {6, 4, 0, 0}, {60, 2, 1, 1},
             {12, 0, 2, 2}},
            /* 4*/
            {{1, 0, 0, 4}, {2, 0, 1, 3}, {6, 1, 0, 3}, {6, 1, 1, 2}, {12, 2, 0, 2}, {1, 4, 0, 0}, {2, 3, 1, 0},
             {6, 3, 0, 1}, {6, 2, 1, 1}},
            /* 5*/ {{1, 0, 4, 0}, {2, 1, 3, 0}},
            /* 6*/
            {{1, 0, 0, 4}, {6, 1, 0, 3}, {8, 0, 1, 3}, {36, 1, 1, 2}, {24, 0, 2, 2}, {24, 0, 3, 1}, {1, 4, 0, 0},
             {6, 3, 0, 1}, {8, 3, 1, 0}, {36, 2, 1, 1}, {24, 2, 2, 0}, {24, 1, 3, 0}, {6, 0, 4, 0}, {60, 1, 2, 1},
             {12, 2, 0, 2}},
            /* 7*/
            {{1, 4, 0, 0}, {6, 3, 1, 0}, {8, 3, 0, 1}, {36, 2, 1, 1}, {24, 2, 0, 2}, {24, 1, 0, 3}, {1, 0, 4, 0},
             {6, 1, 3, 0}, {8, 0, 3, 1}, {36, 1, 2, 1}, {24, 0, 2, 2}, {24, 0, 1, 3}, {6, 0, 0, 4}, {60, 1, 1, 2},
             {12, 2, 2, 0}},
            /* 8*/ {{1, 0, 0, 4}, {2, 1, 0, 3}},
            /* 9*/ {{1, 0, 4, 0}, {2, 0, 3, 1}},
            /*10*/
            {{1, 0, 4, 0}, {2, 1, 3, 0}, {6, 0, 3, 1}, {6, 1, 2, 1}, {12, 0, 2, 2}, {1, 0, 0, 4}, {2, 1, 0, 3},
             {6, 0, 1, 3}, {6, 1, 1, 2}},
            /*11*/ {{1, 0, 0, 4}, {2, 0, 1, 3}},
        };
        auto factorial = [](int n) {
            double f = 1;
            for (int i = 2; i <= n; ++i) f *= i;
            return f;
        };
        for (int b = 0; b < 12; ++b)
            for (const Term& term : terms[b])
                // u^a = (1 - s - t)^a = sum a! / (p! q! r!) (-s)^q (-t)^r
                for (int q = 0; q <= term.a; ++q)
                    for (int r = 0; q + r <= term.a; ++r) {
                        const int p = term.a - q - r;
                        const double multinomial = factorial(term.a) / (factorial(p) * factorial(q) * factorial(r));
                        const double sign = (q + r) % 2 ? -1.0 : 1.0;
                        coeff[b][monomialIndex(term.b + q, term.w + r)] += term.c * multinomial * sign / 12.0;
                    }
        for (int i = 0; i <= 4; ++i)
            for (int j = 0; i + j <= 4; ++j) {
                power[monomialIndex(i, j)][0] = i;
                power[monomialIndex(i, j)][1] = j;
            }
    }
};

const BoxBasis& boxBasis() {
    static const BoxBasis basis;
    return basis;
}

// Derivatives with respect to the sub-patch's own (s, t).
struct LocalDerivatives {
    Vec3 p, ds, dt, dss, dst, dtt;
};

// The patch as a polynomial: coefficient of each monomial s^i t^j, from the 12 points.
// Done once per regular patch, this leaves 15 terms per evaluation instead of 12 x 15.
void toMonomials(const Vec3* points, Vec3* monomials) {
    const BoxBasis& B = boxBasis();
    for (int m = 0; m < kNumMonomials; ++m) {
        monomials[m].setZero();
        for (int b = 0; b < 12; ++b) monomials[m] += B.coeff[b][m] * points[b];
    }
}

template <bool kDerivatives>
LocalDerivatives evalPolynomial(const Vec3* monomial, double s, double t) {
    const BoxBasis& B = boxBasis();
    double sp[5] = {1, s, s * s, s * s * s, s * s * s * s}, tp[5] = {1, t, t * t, t * t * t, t * t * t * t};
    constexpr int kOrders = kDerivatives ? 6 : 1;
    double mono[kOrders][kNumMonomials];
    for (int m = 0; m < kNumMonomials; ++m) {
        const int i = B.power[m][0], j = B.power[m][1];
        mono[0][m] = sp[i] * tp[j];
        if constexpr (kDerivatives) {
            mono[1][m] = i ? i * sp[i - 1] * tp[j] : 0.0;
            mono[2][m] = j ? j * sp[i] * tp[j - 1] : 0.0;
            mono[3][m] = i > 1 ? i * (i - 1) * sp[i - 2] * tp[j] : 0.0;
            mono[4][m] = i && j ? i * j * sp[i - 1] * tp[j - 1] : 0.0;
            mono[5][m] = j > 1 ? j * (j - 1) * sp[i] * tp[j - 2] : 0.0;
        }
    }
    Vec3 out[kOrders];
    for (int o = 0; o < kOrders; ++o) {
        out[o].setZero();
        for (int m = 0; m < kNumMonomials; ++m) out[o] += mono[o][m] * monomial[m];
    }
    LocalDerivatives r;
    r.p = out[0];
    if constexpr (kDerivatives) {
        r.ds = out[1];
        r.dt = out[2];
        r.dss = out[3];
        r.dst = out[4];
        r.dtt = out[5];
    }
    return r;
}

// Chain rule for (s, t) = J (u, v) + b: J is constant, so the Hessian is J^T H J.
SurfacePoint toPatchDerivatives(const LocalDerivatives& d, const Eigen::Matrix2d& J) {
    SurfacePoint r;
    r.p = d.p;
    r.du = d.ds * J(0, 0) + d.dt * J(1, 0);
    r.dv = d.ds * J(0, 1) + d.dt * J(1, 1);
    r.duu = d.dss * (J(0, 0) * J(0, 0)) + d.dst * (2 * J(0, 0) * J(1, 0)) + d.dtt * (J(1, 0) * J(1, 0));
    r.duv = d.dss * (J(0, 0) * J(0, 1)) + d.dst * (J(0, 0) * J(1, 1) + J(0, 1) * J(1, 0)) +
            d.dtt * (J(1, 0) * J(1, 1));
    r.dvv = d.dss * (J(0, 1) * J(0, 1)) + d.dst * (2 * J(0, 1) * J(1, 1)) + d.dtt * (J(1, 1) * J(1, 1));
    return r;
}

// One Loop step splits triangle (a, b, c) into (a, ab, ca), (b, bc, ab), (c, ca, bc) and the
// middle child (ab, bc, ca), corner 0 first in each. The middle child is turned by 180
// degrees relative to its parent, so its map has a negative diagonal: (s, t) -> child
// coordinates, with the Jacobian returned in J.
int childOf(double s, double t) {
    if (s + t < 0.5) return 0;
    if (s >= 0.5) return 1;
    if (t >= 0.5) return 2;
    return 3;
}

void toChild(int child, double& s, double& t, Eigen::Matrix2d& J) {
    const double s0 = s, t0 = t;
    switch (child) {
        case 0:
            s = 2 * s0, t = 2 * t0;
            J << 2, 0, 0, 2;
            break;
        case 1:
            s = 2 * t0, t = 2 - 2 * s0 - 2 * t0;
            J << 0, 2, -2, -2;
            break;
        case 2:
            s = 2 - 2 * s0 - 2 * t0, t = 2 * s0;
            J << -2, -2, 2, 0;
            break;
        default:
            s = 2 * s0 + 2 * t0 - 1, t = 1 - 2 * s0;
            J << 2, 2, -2, 0;
            break;
    }
}

// ---------------------------------------------------------------------------------------
// A small piece of a triangle mesh, refined with Loop's rules where the rules have all
// their input. Used at preparation time only: on the control mesh (P = Vec3) around one
// face, and symbolically (P = weight vector over labelled inputs) to build the per-valence
// subdivision tables.

template <class P>
struct LocalMesh {
    std::vector<P> points;
    std::vector<bool> available;
    std::vector<Tri> faces;
    std::vector<std::vector<int>> vertexFaces;
    std::map<std::pair<int, int>, int> edgePoint;  // parent edge (min, max) -> its point here

    void buildIncidence() {
        vertexFaces.assign(points.size(), {});
        for (int f = 0; f < int(faces.size()); ++f)
            for (int v : faces[f]) vertexFaces[v].push_back(f);
    }

    // Neighbours of V in counter-clockwise order, or empty if V's fan is not closed here.
    std::vector<int> ring(int v) const {
        std::vector<std::pair<int, int>> next;  // (a, b) for each face (v, a, b)
        for (int f : vertexFaces[v]) {
            const Tri& t = faces[f];
            const int i = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
            next.emplace_back(t[(i + 1) % 3], t[(i + 2) % 3]);
        }
        if (next.size() < 3) return {};
        std::vector<int> out;
        int cur = next[0].first;
        for (std::size_t k = 0; k < next.size(); ++k) {
            out.push_back(cur);
            auto it = std::find_if(next.begin(), next.end(), [cur](const auto& e) { return e.first == cur; });
            if (it == next.end()) return {};
            cur = it->second;
        }
        if (cur != out[0]) return {};
        return out;
    }

    LocalMesh refine() const {
        LocalMesh out;
        const int V = int(points.size());
        out.points.resize(V);
        out.available.assign(V, false);
        for (int v = 0; v < V; ++v) {
            if (!available[v] || vertexFaces[v].empty()) continue;
            const std::vector<int> r = ring(v);
            if (r.empty()) continue;
            const int n = int(r.size());
            const double beta = loopBeta(n);
            P sum = points[v] * 0.0;
            for (int j : r) sum += points[j];
            out.points[v] = (1.0 - n * beta) * points[v] + beta * sum;
            out.available[v] = true;
        }
        std::map<std::pair<int, int>, std::vector<int>> opposite;
        for (const Tri& f : faces)
            for (int i = 0; i < 3; ++i) opposite[std::minmax(f[i], f[(i + 1) % 3])].push_back(f[(i + 2) % 3]);
        for (const auto& [e, opp] : opposite) {
            if (opp.size() != 2) continue;
            out.edgePoint[e] = int(out.points.size());
            out.points.push_back(3.0 / 8.0 * (points[e.first] + points[e.second]) +
                                 1.0 / 8.0 * (points[opp[0]] + points[opp[1]]));
            out.available.push_back(true);
        }
        auto edge = [&](int a, int b) {
            auto it = out.edgePoint.find(std::minmax(a, b));
            return it == out.edgePoint.end() ? -1 : it->second;
        };
        for (const Tri& f : faces) {
            const int a = f[0], b = f[1], c = f[2];
            const int ab = edge(a, b), bc = edge(b, c), ca = edge(c, a);
            const Tri children[4] = {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}};
            for (const Tri& ch : children)
                if (std::all_of(ch.begin(), ch.end(), [&](int i) { return i >= 0 && out.available[i]; }))
                    out.faces.push_back(ch);
        }
        out.buildIncidence();
        return out;
    }

    int edgePointOf(int a, int b) const {
        auto it = edgePoint.find(std::minmax(a, b));
        if (it == edgePoint.end()) throw std::logic_error("exact Loop evaluator: missing edge point");
        return it->second;
    }
};

std::vector<int> rotatedTo(std::vector<int> ring, int first) {
    auto it = std::find(ring.begin(), ring.end(), first);
    if (it == ring.end()) throw std::logic_error("exact Loop evaluator: vertex not in ring");
    std::rotate(ring.begin(), it, ring.end());
    return ring;
}

// The 12 box-spline points (Stam's order) of the regular triangle (U, V, W).
template <class P>
std::array<int, 12> boxStencil(const LocalMesh<P>& m, int U, int V, int W) {
    const std::vector<int> ru = rotatedTo(m.ring(U), V), rv = rotatedTo(m.ring(V), W), rw = rotatedTo(m.ring(W), U);
    if (ru.size() != 6 || rv.size() != 6 || rw.size() != 6 || ru[1] != W || rv[1] != U || rw[1] != V)
        throw std::logic_error("exact Loop evaluator: regular stencil around a non-regular triangle");
    // ru = [V, W, U+W-V, 2U-V, 2U-W, U+V-W], rv = [W, U, U+V-W, 2V-W, 2V-U, V+W-U],
    // rw = [U, V, V+W-U, 2W-U, 2W-V, U+W-V].
    return {ru[4], ru[3], ru[5], U, ru[2], rv[3], V, W, rw[4], rv[4], rv[5], rw[3]};
}

// The (N + 6)-point neighbourhood of a triangle (c, r0, r1) whose only extraordinary corner
// is c (valence N): [c, r_0..r_{N-1} (c's ring, counter-clockwise), e1, e2, e3, f2, f3] with
// ring(r0) = [r1, c, r_{N-1}, e1, e2, e3] and ring(r1) = [c, r0, e3, f2, f3, r2].
template <class P>
std::vector<int> extraordinaryNeighbourhood(const LocalMesh<P>& m, int c, int r0, int r1) {
    const std::vector<int> rc = rotatedTo(m.ring(c), r0);
    const int N = int(rc.size());
    if (N < 3 || rc[1] != r1) throw std::logic_error("exact Loop evaluator: bad extraordinary ring");
    const std::vector<int> ra = rotatedTo(m.ring(r0), r1), rb = rotatedTo(m.ring(r1), c);
    if (ra.size() != 6 || rb.size() != 6 || ra[1] != c || ra[2] != rc[N - 1] || rb[1] != r0 || rb[2] != ra[5] ||
        rb[5] != rc[2 % N])
        throw std::logic_error("exact Loop evaluator: extraordinary vertex not isolated");
    std::vector<int> out = rc;
    out.insert(out.begin(), c);
    out.insert(out.end(), {ra[3], ra[4], ra[5], rb[3], rb[4]});
    return out;
}

// ---------------------------------------------------------------------------------------
// Per-valence tables: one Loop step of the (N + 6)-point neighbourhood, as sparse rows.

struct SparseRows {
    std::vector<int> start{0};
    std::vector<int> column;
    std::vector<double> weight;
    void addRow(const Eigen::VectorXd& row) {
        for (int i = 0; i < int(row.size()); ++i)
            if (row[i] != 0.0) {
                column.push_back(i);
                weight.push_back(row[i]);
            }
        start.push_back(int(column.size()));
    }
    Vec3 apply(int row, const Vec3* x) const {
        Vec3 r = Vec3::Zero();
        for (int k = start[row]; k < start[row + 1]; ++k) r += weight[k] * x[column[k]];
        return r;
    }
};

struct ValenceTables {
    int valence = 0;
    SparseRows cornerStep;                // (N + 6) -> the corner child's (N + 6) points
    std::array<SparseRows, 3> childBox;   // (N + 6) -> 12 box-spline points of children 1, 2, 3
    double limitCentre = 0, limitRing = 0;
    std::vector<double> tangentMask[2];   // along the edges to r0 and r1, per ring point

    explicit ValenceTables(int N) : valence(N) {
        const int n = N + 6;
        LocalMesh<Eigen::VectorXd> L;
        for (int i = 0; i < n; ++i) L.points.push_back(Eigen::VectorXd::Unit(n, i));
        L.available.assign(n, true);
        const int c = 0, e1 = N + 1, e2 = N + 2, e3 = N + 3, f2 = N + 4, f3 = N + 5;
        auto r = [N](int i) { return 1 + ((i % N) + N) % N; };
        for (int i = 0; i < N; ++i) L.faces.push_back({c, r(i), r(i + 1)});
        L.faces.insert(L.faces.end(), {{r(0), r(N - 1), e1}, {r(0), e1, e2}, {r(0), e2, e3}, {r(0), e3, r(1)},
                                       {r(1), e3, f2}, {r(1), f2, f3}, {r(1), f3, r(2)}});
        L.buildIncidence();
        const LocalMesh<Eigen::VectorXd> L1 = L.refine();
        const int cr0 = L1.edgePointOf(c, r(0)), cr1 = L1.edgePointOf(c, r(1)), r01 = L1.edgePointOf(r(0), r(1));
        for (int label : extraordinaryNeighbourhood(L1, c, cr0, cr1)) cornerStep.addRow(L1.points[label]);
        const std::array<int, 12> stencils[3] = {boxStencil(L1, r(0), r01, cr0), boxStencil(L1, r(1), cr1, r01),
                                                 boxStencil(L1, cr0, r01, cr1)};
        for (int k = 0; k < 3; ++k)
            for (int label : stencils[k]) childBox[k].addRow(L1.points[label]);
        limitRing = limitRingWeight(N);
        limitCentre = 1.0 - N * limitRing;
        const double scale = 1.0 / (N * subdominantEigenvalue(N));
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < N; ++i) tangentMask[j].push_back(scale * std::cos(2.0 * M_PI * (i - j) / N));
    }

    Vec3 limitPoint(const Vec3* x) const {
        Vec3 sum = Vec3::Zero();
        for (int i = 1; i <= valence; ++i) sum += x[i];
        return limitCentre * x[0] + limitRing * sum;
    }
};

// ---------------------------------------------------------------------------------------

class ExactLoopEvaluator final : public PatchEvaluator {
public:
    explicit ExactLoopEvaluator(const TriMesh& control) : control_(control) {
        const int nv = int(control.points.size());
        vertexFaces_.assign(nv, {});
        for (int f = 0; f < int(control.faces.size()); ++f)
            for (int v : control.faces[f]) vertexFaces_[v].push_back(f);
        int maxValence = 0;
        for (const auto& fs : vertexFaces_) maxValence = std::max(maxValence, int(fs.size()));
        tables_.resize(maxValence + 1);
        for (const auto& fs : vertexFaces_) {
            const int N = int(fs.size());
            if (N < 3) throw InputError("exact Loop evaluator: vertex of valence " + std::to_string(N));
            if (N != 6 && !tables_[N]) tables_[N] = std::make_unique<ValenceTables>(N);
        }
        patches_.resize(control.faces.size());
    }

    void preparePatch(int k, PatchInfo& info) override {
        // The faces around the three corners: everything the patch depends on.
        const Tri& face = control_.faces[k];
        LocalMesh<Vec3> L;
        std::map<int, int> local;
        auto localIndex = [&](int g) {
            auto [it, inserted] = local.emplace(g, int(L.points.size()));
            if (inserted) {
                L.points.push_back(control_.points[g]);
                L.available.push_back(true);
                info.controlVertices.push_back(g);
            }
            return it->second;
        };
        info.controlVertices.clear();
        for (int corner : face) localIndex(corner);
        std::vector<int> seen;
        for (int corner : face)
            for (int f : vertexFaces_[corner]) {
                if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;
                seen.push_back(f);
                const Tri& t = control_.faces[f];
                L.faces.push_back({localIndex(t[0]), localIndex(t[1]), localIndex(t[2])});
            }
        L.buildIncidence();

        Patch& patch = patches_[k];
        patch.points.clear();
        info.regular = !info.touchesExtraordinary();
        patch.regular = info.regular;
        if (patch.regular) {
            // controlVertices holds every local vertex, in local order: reorder to the stencil's.
            const std::vector<int> global = info.controlVertices;
            info.controlVertices.clear();
            info.patchPoints.clear();
            for (int i : boxStencil(L, 0, 1, 2)) {
                info.patchPoints.push_back(L.points[i]);
                info.controlVertices.push_back(global[i]);
            }
            patch.points.resize(kNumMonomials);
            toMonomials(info.patchPoints.data(), patch.points.data());
            return;
        }

        // One step isolates the extraordinary corners: each child has at most one.
        const LocalMesh<Vec3> L1 = L.refine();
        std::vector<int> used;
        auto append = [&](SubPatch& sub, const std::vector<int>& labels) {
            sub.offset = int(patch.points.size());
            for (int i : labels) {
                patch.points.push_back(L1.points[i]);
                used.push_back(i);
            }
            if (sub.valence == 6) {  // replaced by its polynomial, see toMonomials
                Vec3 monomials[kNumMonomials];
                toMonomials(patch.points.data() + sub.offset, monomials);
                patch.points.resize(sub.offset);
                patch.points.insert(patch.points.end(), monomials, monomials + kNumMonomials);
            }
        };
        for (int i = 0; i < 3; ++i) {
            const int a = i, b = (i + 1) % 3, c = (i + 2) % 3;  // local indices of the corners
            const int ab = L1.edgePointOf(a, b), ca = L1.edgePointOf(c, a);
            SubPatch& sub = patch.sub[i];
            sub.valence = info.cornerValence[i];
            if (sub.valence == 6) {
                const std::array<int, 12> s = boxStencil(L1, a, ab, ca);
                append(sub, {s.begin(), s.end()});
            } else {
                append(sub, extraordinaryNeighbourhood(L1, a, ab, ca));
            }
        }
        const std::array<int, 12> middle = boxStencil(L1, L1.edgePointOf(0, 1), L1.edgePointOf(1, 2), L1.edgePointOf(2, 0));
        patch.sub[3].valence = 6;
        append(patch.sub[3], {middle.begin(), middle.end()});
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
        info.patchPoints.clear();
        for (int i : used) info.patchPoints.push_back(L1.points[i]);
    }

    SurfacePoint evaluate(int patch, double u, double v) const override { return eval<true>(patch, u, v); }
    Vec3 position(int patch, double u, double v) const override { return eval<false>(patch, u, v).p; }

private:
    struct SubPatch {
        int valence = 6;  // 6: the box spline's 15 monomial coefficients; else the (valence + 6)-point neighbourhood
        int offset = 0;   // into Patch::points
    };
    struct Patch {
        bool regular = true;
        std::array<SubPatch, 4> sub{};
        std::vector<Vec3> points;  // per sub-patch, at its offset (the whole patch if regular)
    };

    template <bool kDerivatives>
    SurfacePoint eval(int k, double u, double v) const {
        const Patch& patch = patches_[k];
        Eigen::Matrix2d J = Eigen::Matrix2d::Identity();
        if (patch.regular) return finish<kDerivatives>(patch.points.data(), u, v, J, Vec3::Zero());
        const int child = childOf(u, v);
        toChild(child, u, v, J);
        const SubPatch& sub = patch.sub[child];
        const Vec3* pts = patch.points.data() + sub.offset;
        if (sub.valence == 6) return finish<kDerivatives>(pts, u, v, J, Vec3::Zero());
        return evalExtraordinary<kDerivatives>(*tables_[sub.valence], pts, u, v, J);
    }

    template <bool kDerivatives>
    static SurfacePoint finish(const Vec3* monomials, double s, double t, const Eigen::Matrix2d& J, const Vec3& origin) {
        const LocalDerivatives d = evalPolynomial<kDerivatives>(monomials, s, t);
        SurfacePoint r;
        if constexpr (kDerivatives) r = toPatchDerivatives(d, J);
        r.p = d.p + origin;
        return r;
    }

    // Sub-triangle (c, r0, r1) with the EV c at (s, t) = (0, 0); J maps patch (u, v) to (s, t).
    template <bool kDerivatives>
    static SurfacePoint evalExtraordinary(const ValenceTables& T, const Vec3* neighbourhood, double s, double t,
                                          Eigen::Matrix2d J) {
        const int N = T.valence, n = N + 6;
        s = std::max(s, 0.0);
        t = std::max(t, 0.0);
        if (s + t == 0.0) {
            SurfacePoint r;
            r.p = T.limitPoint(neighbourhood);
            if constexpr (kDerivatives) {
                LocalDerivatives d;
                d.ds.setZero();
                d.dt.setZero();
                for (int i = 0; i < N; ++i) {
                    d.ds += T.tangentMask[0][i] * neighbourhood[1 + i];
                    d.dt += T.tangentMask[1][i] * neighbourhood[1 + i];
                }
                d.dss = d.dst = d.dtt = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
                const Vec3 p = r.p;
                r = toPatchDerivatives(d, J);
                r.p = p;
                r.duu = r.duv = r.dvv = d.dss;
            }
            return r;
        }
        // Two buffers of neighbourhood points; on the stack unless the valence is huge.
        constexpr int kStackPoints = 48;
        std::array<Vec3, 2 * kStackPoints> stackBuffer;
        std::vector<Vec3> heapBuffer;
        Vec3* cur = stackBuffer.data();
        if (n > kStackPoints) {
            heapBuffer.resize(2 * n);
            cur = heapBuffer.data();
        }
        Vec3* next = cur + n;
        // Points relative to the limit point of the EV, re-centred every step: they shrink
        // towards it, and their differences, which carry the derivatives, keep full relative
        // precision however deep the recursion goes.
        Vec3 origin = T.limitPoint(neighbourhood);
        for (int i = 0; i < n; ++i) cur[i] = neighbourhood[i] - origin;
        while (s + t < 0.5) {
            for (int i = 0; i < n; ++i) next[i] = T.cornerStep.apply(i, cur);
            std::swap(cur, next);
            const Vec3 drift = T.limitPoint(cur);
            origin += drift;
            for (int i = 0; i < n; ++i) cur[i] -= drift;
            s *= 2;
            t *= 2;
            J *= 2;
        }
        const int child = childOf(s, t);
        Eigen::Matrix2d Jc;
        toChild(child, s, t, Jc);
        const SparseRows& rows = T.childBox[child - 1];
        Vec3 box[12], monomials[kNumMonomials];
        for (int i = 0; i < 12; ++i) box[i] = rows.apply(i, cur);
        toMonomials(box, monomials);
        return finish<kDerivatives>(monomials, s, t, Jc * J, origin);
    }

    TriMesh control_;
    std::vector<std::vector<int>> vertexFaces_;
    std::vector<std::unique_ptr<ValenceTables>> tables_;  // by valence; null for 6 and absent ones
    std::vector<Patch> patches_;
};

}  // namespace

std::unique_ptr<PatchEvaluator> makeExactLoopEvaluator(const TriMesh& control) {
    return std::make_unique<ExactLoopEvaluator>(control);
}

}  // namespace medialoop
