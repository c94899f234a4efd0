// The EV table's filter and sort (EvTable.h), as the panel's valence/curvature/status combos and
// its sortable headers use them.
#include "EvTable.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace explorer;

namespace {

EvRow row(int vertex, int valence, double inner, int innerStatus = 0, double innerB = std::nan("")) {
    EvRow r;
    r.vertex = vertex;
    r.valence = valence;
    r.unbounded = valence == 3 || valence >= 7;
    r.alpha = 1.0 + 0.1 * valence;
    r.radius[0] = inner;
    r.status[0] = innerStatus;
    r.radius[2] = innerB;
    r.status[2] = std::isnan(innerB) ? -1 : 0;
    return r;
}

const int kFocal = 2, kSingular = 4;  // medialoop::SphereStatus

std::vector<EvRow> rows() {
    return {row(0, 4, 0.06), row(1, 8, 0.14, kSingular, 0.15), row(2, 4, 0.05, kFocal), row(3, 9, 0.02, kSingular),
            row(4, 8, 0.13, 0, 0.14), row(5, 3, HUGE_VAL), row(6, 5, std::nan(""))};
}

}  // namespace

TEST(EvTable, UnfilteredAndUnsortedIsByVertex) {
    EXPECT_EQ(evTableOrder(rows(), EvFilter{}, EvSort{}), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(EvTable, FilterByValence) {
    EvFilter f;
    f.valence = 8;
    EXPECT_EQ(evTableOrder(rows(), f, EvSort{}), (std::vector<int>{1, 4}));
    f.valence = 7;
    EXPECT_TRUE(evTableOrder(rows(), f, EvSort{}).empty());
    EXPECT_EQ(evValences(rows()), (std::vector<int>{3, 4, 5, 8, 9}));
}

TEST(EvTable, FilterByCurvatureAndStatus) {
    EvFilter f;
    f.curvature = EvFilter::Curvature::Unbounded;
    EXPECT_EQ(evTableOrder(rows(), f, EvSort{}), (std::vector<int>{1, 3, 4, 5}));
    f.curvature = EvFilter::Curvature::Bounded;
    EXPECT_EQ(evTableOrder(rows(), f, EvSort{}), (std::vector<int>{0, 2, 6}));
    f = EvFilter{};
    f.status = kSingular;
    EXPECT_EQ(evTableOrder(rows(), f, EvSort{}), (std::vector<int>{1, 3}));
    f.valence = 9;  // filters combine
    EXPECT_EQ(evTableOrder(rows(), f, EvSort{}), (std::vector<int>{3}));
}

TEST(EvTable, SortByRadiusEitherWayNoValueLast) {
    EvSort s;
    s.column = EvColumn::Inner;
    // inf (unbounded) is the largest value; NaN (no sphere) last in both directions.
    EXPECT_EQ(evTableOrder(rows(), EvFilter{}, s), (std::vector<int>{3, 2, 0, 4, 1, 5, 6}));
    s.ascending = false;
    EXPECT_EQ(evTableOrder(rows(), EvFilter{}, s), (std::vector<int>{5, 1, 4, 0, 2, 3, 6}));
    s.column = EvColumn::InnerB;  // B's radii: only two rows have them
    EXPECT_EQ(evTableOrder(rows(), EvFilter{}, s), (std::vector<int>{1, 4, 0, 2, 3, 5, 6}));
}

TEST(EvTable, SortByValenceTiesByVertex) {
    EvSort s;
    s.column = EvColumn::Valence;
    s.ascending = false;
    EXPECT_EQ(evTableOrder(rows(), EvFilter{}, s), (std::vector<int>{3, 1, 4, 6, 0, 2, 5}));
}

// --ev-table / batch "ev_table": the panel's filter row and header sort as text.
TEST(EvTable, SpecSetsFilterAndSort) {
    EvFilter f;
    EvSort o;
    parseEvTableSpec("valence=8,curvature=unbounded,status=singular,sort=in-desc", f, o);
    EXPECT_EQ(f.valence, 8);
    EXPECT_EQ(f.curvature, EvFilter::Curvature::Unbounded);
    EXPECT_EQ(f.status, kSingular);
    EXPECT_EQ(o.column, EvColumn::Inner);
    EXPECT_FALSE(o.ascending);
    EXPECT_EQ(evTableOrder(rows(), f, o), (std::vector<int>{1}));
    // Every key optional; a later spec replaces the whole state (no key: no filter, by vertex).
    parseEvTableSpec("sort=out-b", f, o);
    EXPECT_EQ(f.valence, 0);
    EXPECT_EQ(f.status, -1);
    EXPECT_EQ(o.column, EvColumn::OuterB);
    EXPECT_TRUE(o.ascending);
    parseEvTableSpec("valence=4,sort=in", f, o);
    EXPECT_EQ(evTableOrder(rows(), f, o), (std::vector<int>{2, 0}));
}

TEST(EvTable, BadSpecsNameTheBadPart) {
    EvFilter f;
    f.valence = 5;
    EvSort o;
    for (const char* bad : {"valence=two", "valence=2", "curvature=flat", "status=converged", "sort=radius",
                            "sort=in-down", "colour=red", "valence"}) {
        try {
            parseEvTableSpec(bad, f, o);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const std::exception& e) {
            const std::string what = e.what();
            const std::string b(bad);
            // The value, or the key when the key is unknown.
            const std::string part = b.rfind("colour", 0) == 0 ? "colour" : b.substr(b.find('=') + 1);
            EXPECT_NE(what.find(part), std::string::npos) << bad << ": " << what;
        }
    }
    EXPECT_EQ(f.valence, 5) << "a bad spec leaves the table as it was";
}

TEST(EvTable, CsvListsTheFilteredRowsInTheirOrder) {
    EvFilter f;
    EvSort o;
    parseEvTableSpec("valence=8,sort=in-desc", f, o);
    const std::vector<EvRow> r = rows();
    const std::string csv = evTableCsv(r, evTableOrder(r, f, o), true);
    EXPECT_EQ(csv,
              "vertex,valence,curvature,alpha,in,in_status,out,out_status,in_b,in_b_status,out_b,out_b_status\n"
              "1,8,unbounded,1.8,0.14,singular,0,,0.15,converged,0,\n"
              "4,8,unbounded,1.8,0.13,converged,0,,0.14,converged,0,\n");
    // Without B: no starred columns; an unbounded sphere is inf, none is empty.
    parseEvTableSpec("valence=3", f, o);
    EXPECT_EQ(evTableCsv(r, evTableOrder(r, f, o), false),
              "vertex,valence,curvature,alpha,in,in_status,out,out_status\n5,3,unbounded,1.3,inf,converged,0,\n");
}
