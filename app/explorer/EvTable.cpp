#include "EvTable.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace explorer {

bool EvFilter::accepts(const EvRow& row) const {
    if (valence > 0 && row.valence != valence) return false;
    if (curvature == Curvature::Bounded && row.unbounded) return false;
    if (curvature == Curvature::Unbounded && !row.unbounded) return false;
    if (status >= 0 && std::none_of(std::begin(row.status), std::end(row.status), [&](int s) { return s == status; }))
        return false;
    return true;
}

namespace {

// The sorted value; NaN for none.
double key(const EvRow& r, EvColumn c) {
    switch (c) {
        case EvColumn::Vertex: return r.vertex;
        case EvColumn::Valence: return r.valence;
        case EvColumn::Curvature: return r.unbounded ? 1 : 0;
        case EvColumn::Alpha: return r.alpha;
        case EvColumn::Inner: return r.radius[0];
        case EvColumn::Outer: return r.radius[1];
        case EvColumn::InnerB: return r.radius[2];
        case EvColumn::OuterB: return r.radius[3];
    }
    return std::nan("");
}

}  // namespace

std::vector<int> evTableOrder(const std::vector<EvRow>& rows, const EvFilter& filter, const EvSort& sort) {
    std::vector<int> order;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (filter.accepts(rows[i])) order.push_back(int(i));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const EvRow &x = rows[std::size_t(a)], &y = rows[std::size_t(b)];
        const double kx = key(x, sort.column), ky = key(y, sort.column);
        const bool nx = std::isnan(kx), ny = std::isnan(ky);
        if (nx != ny) return ny;  // values first, none last
        if (!nx && kx != ky) return sort.ascending ? kx < ky : kx > ky;
        return x.vertex < y.vertex;
    });
    return order;
}

std::vector<int> evValences(const std::vector<EvRow>& rows) {
    std::vector<int> v;
    for (const EvRow& r : rows) v.push_back(r.valence);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

}  // namespace explorer
