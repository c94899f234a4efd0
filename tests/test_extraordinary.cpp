// Loop's eigenstructure at extraordinary vertices (mesh/ExtraordinaryVertices.h) against the
// eigenvalues of the 1-ring subdivision matrix assembled here from Loop's rules and
// decomposed numerically, and the bounded-curvature verdict per valence.
#include "TestUtil.h"

#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace medialoop;

namespace {

// Eigenvalues (real, descending) of the (n+1) x (n+1) matrix that maps an EV and its 1-ring
// to the same points one Loop step later: the vertex rule for the EV, the edge rule
// 3/8, 3/8, 1/8, 1/8 for each new 1-ring point.
std::vector<double> oneRingEigenvalues(int n) {
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n + 1, n + 1);
    const double beta = mltest::loopBeta(n);
    S(0, 0) = 1 - n * beta;
    for (int i = 1; i <= n; ++i) S(0, i) = beta;
    for (int i = 0; i < n; ++i) {
        S(1 + i, 0) = 3.0 / 8.0;
        S(1 + i, 1 + i) = 3.0 / 8.0;
        S(1 + i, 1 + (i + 1) % n) += 1.0 / 8.0;
        S(1 + i, 1 + (i + n - 1) % n) += 1.0 / 8.0;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(S);
    std::vector<double> ev;
    for (int i = 0; i <= n; ++i) {
        EXPECT_NEAR(es.eigenvalues()[i].imag(), 0.0, 1e-12);
        ev.push_back(es.eigenvalues()[i].real());
    }
    std::sort(ev.rbegin(), ev.rend());
    return ev;
}

bool contains(const std::vector<double>& v, double x, int times) {
    return std::count_if(v.begin(), v.end(), [&](double y) { return std::abs(y - x) < 1e-12; }) >= times;
}

}  // namespace

TEST(Extraordinary, EigenvaluesMatchTheOneRingSubdivisionMatrix) {
    for (int n = 3; n <= 16; ++n) {
        SCOPED_TRACE("valence " + std::to_string(n));
        const LoopEigenstructure e = loopEigenstructure(n);
        const std::vector<double> ev = oneRingEigenvalues(n);
        EXPECT_NEAR(ev[0], 1.0, 1e-12);
        // lambda1 is the subdominant eigenvalue, a pair (cos and sin of theta).
        EXPECT_NEAR(ev[1], e.lambda1, 1e-12);
        EXPECT_NEAR(ev[2], e.lambda1, 1e-12);
        // Loop's beta makes the j = 0 mode lambda1^2; the j = 2 pair is mu (for n >= 4).
        EXPECT_TRUE(contains(ev, e.lambda1 * e.lambda1, 1));
        if (n >= 5) {
            EXPECT_TRUE(contains(ev, e.mu, 2));
        } else if (n == 4) {
            EXPECT_TRUE(contains(ev, e.mu, 1));  // j = 2 = -2 for n = 4: one eigenvalue
        }
        // nothing in the 1-ring lies between lambda1 and mu (other than lambda1^2)
        for (double x : ev) {
            if (n >= 4 && x < e.lambda1 - 1e-12 && std::abs(x - e.lambda1 * e.lambda1) > 1e-12) {
                EXPECT_LE(x, e.mu + 1e-12);
            }
        }
    }
}

TEST(Extraordinary, CurvatureIsBoundedExactlyForValencesFourToSix) {
    for (int n = 3; n <= 30; ++n) {
        const LoopEigenstructure e = loopEigenstructure(n);
        EXPECT_EQ(e.boundedCurvature, n >= 4 && n <= 6) << "valence " << n;
        EXPECT_EQ(e.alpha >= 2 - 1e-12, e.boundedCurvature) << "valence " << n;
        if (n >= 7) {
            EXPECT_GT(e.mu, e.lambda1 * e.lambda1) << "valence " << n;
        }
    }
    EXPECT_NEAR(loopEigenstructure(6).alpha, 2.0, 1e-12);
    // Valence 3: lambda1 = 1/4, the outer eigenvalue 1/8 dominates lambda1^2 = 1/16: height ~ rho^1.5.
    EXPECT_NEAR(loopEigenstructure(3).lambda1, 0.25, 1e-15);
    EXPECT_NEAR(loopEigenstructure(3).alpha, 1.5, 1e-12);
    // alpha decreases with valence above 7: the saddle grows ever sharper.
    for (int n = 7; n < 30; ++n) EXPECT_GT(loopEigenstructure(n).alpha, loopEigenstructure(n + 1).alpha);
}

TEST(Extraordinary, ListsEveryVertexOfValenceOtherThanSix) {
    for (int n : {3, 4, 5, 7, 9}) {
        const TriMesh m = mltest::makeBipyramid(n);
        const std::vector<ExtraordinaryVertex> evs = extraordinaryVertices(m);
        const std::vector<int> val = mltest::valences(m);
        int expected = 0;
        for (int v : val) expected += v != 6;
        ASSERT_EQ(int(evs.size()), expected);
        for (const auto& ev : evs) {
            EXPECT_EQ(ev.eigen.valence, val[ev.vertex]);
            EXPECT_EQ(ev.singular(), !(val[ev.vertex] >= 4 && val[ev.vertex] <= 6));
        }
    }
}
