#pragma once
// The EV panel's table as data (no ImGui): one row per extraordinary vertex, a filter
// (valence, bounded/unbounded curvature, sphere status) and a sort by any column, so that a
// mesh's 150 EVs can be narrowed to, say, the valence-9 ones with singular spheres, largest
// radius first. ExtraordinaryLayer fills the rows and draws the order this returns.
#include <string>
#include <vector>

namespace explorer {

// The table's columns, in its order.
enum class EvColumn { Vertex, Valence, Curvature, Alpha, Inner, Outer, InnerB, OuterB };

struct EvRow {
    int vertex = 0;
    int valence = 0;
    bool unbounded = false;  // unbounded curvature (valence 3 or >= 7: a singular EV)
    double alpha = 0;
    // Radii in units of D per run (A: in/out, B: in*/out*); NaN: none, +inf: unbounded sphere.
    double radius[4] = {0, 0, 0, 0};
    // medialoop::SphereStatus as int per radius (-1: none).
    int status[4] = {-1, -1, -1, -1};
};

struct EvFilter {
    int valence = 0;  // 0: every valence; else only this one
    enum class Curvature { Any, Bounded, Unbounded } curvature = Curvature::Any;
    // Only rows with a sphere (of either run) of this status (-1: any), e.g. focal or singular.
    int status = -1;
    bool accepts(const EvRow& row) const;
};

struct EvSort {
    EvColumn column = EvColumn::Vertex;
    bool ascending = true;
};

// Indices into ROWS that pass FILTER, in SORT's order; ties by vertex (a stable table). Rows
// without the sorted value (NaN radius) go last in either direction.
std::vector<int> evTableOrder(const std::vector<EvRow>& rows, const EvFilter& filter, const EvSort& sort);

// The valences present, ascending (for the filter's combo).
std::vector<int> evValences(const std::vector<EvRow>& rows);

// The table's filter and sort as text, for headless renders and batch jobs (--ev-table,
// batch "ev_table"): comma-separated KEY=VALUE, every key optional, e.g.
// "valence=9,curvature=unbounded,status=singular,sort=in-desc". Keys: valence (a number or
// all), curvature (any, bounded, unbounded), status (any, focal, iteration-cap, singular),
// sort (vertex, valence, curvature, alpha, in, out, in-b, out-b, each optionally -asc/-desc).
// Throws medialoop::InputError naming the bad part.
void parseEvTableSpec(const std::string& spec, EvFilter& filter, EvSort& sort);

// The rows ORDER lists (evTableOrder) as CSV, a header line first: vertex, valence, curvature
// (bounded/unbounded), alpha, then per radius (in, out; with B also in_b, out_b) the radius in D
// (empty: none, inf: unbounded) and its status (medialoop::toString(SphereStatus)).
std::string evTableCsv(const std::vector<EvRow>& rows, const std::vector<int>& order, bool withB);

}  // namespace explorer
