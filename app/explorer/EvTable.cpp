#include "EvTable.h"

#include "medialoop/base/Errors.h"
#include "medialoop/medial/MedialSpheres.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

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

namespace {

struct ColumnName {
    const char* name;
    EvColumn column;
};
constexpr ColumnName kColumns[] = {{"vertex", EvColumn::Vertex}, {"valence", EvColumn::Valence},
                                   {"curvature", EvColumn::Curvature}, {"alpha", EvColumn::Alpha},
                                   {"in", EvColumn::Inner}, {"out", EvColumn::Outer},
                                   {"in-b", EvColumn::InnerB}, {"out-b", EvColumn::OuterB}};

}  // namespace

void parseEvTableSpec(const std::string& spec, EvFilter& filter, EvSort& sort) {
    using medialoop::InputError;
    EvFilter f;
    EvSort o;
    std::stringstream in(spec);
    std::string part;
    while (std::getline(in, part, ',')) {
        if (part.empty()) continue;
        const std::size_t eq = part.find('=');
        if (eq == std::string::npos) throw InputError("ev table: '" + part + "' is not KEY=VALUE");
        const std::string k = part.substr(0, eq), v = part.substr(eq + 1);
        if (k == "valence") {
            if (v == "all") {
                f.valence = 0;
            } else {
                int n = 0;
                const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
                if (ec != std::errc() || end != v.data() + v.size() || n < 3 || n > 1000)
                    throw InputError("ev table: valence must be a number >= 3 or all, got '" + v + "'");
                f.valence = n;
            }
        } else if (k == "curvature") {
            if (v == "any") f.curvature = EvFilter::Curvature::Any;
            else if (v == "bounded") f.curvature = EvFilter::Curvature::Bounded;
            else if (v == "unbounded") f.curvature = EvFilter::Curvature::Unbounded;
            else throw InputError("ev table: curvature must be any, bounded or unbounded, got '" + v + "'");
        } else if (k == "status") {
            if (v == "any") f.status = -1;
            else if (v == "focal") f.status = int(medialoop::SphereStatus::Focal);
            else if (v == "iteration-cap") f.status = int(medialoop::SphereStatus::IterationCap);
            else if (v == "singular") f.status = int(medialoop::SphereStatus::Singular);
            else throw InputError("ev table: status must be any, focal, iteration-cap or singular, got '" + v + "'");
        } else if (k == "sort") {
            std::string name = v;
            o.ascending = true;
            for (const char* suffix : {"-desc", "-asc"}) {
                const std::string x(suffix);
                if (name.size() > x.size() && name.compare(name.size() - x.size(), x.size(), x) == 0) {
                    name.resize(name.size() - x.size());
                    o.ascending = x == "-asc";
                    break;
                }
            }
            const auto* c = std::find_if(std::begin(kColumns), std::end(kColumns),
                                         [&](const ColumnName& cn) { return name == cn.name; });
            if (c == std::end(kColumns))
                throw InputError("ev table: sort must be vertex, valence, curvature, alpha, in, out, in-b or out-b "
                                 "(with -asc or -desc), got '" + v + "'");
            o.column = c->column;
        } else {
            throw InputError("ev table: unknown key '" + k + "' (known: valence, curvature, status, sort)");
        }
    }
    filter = f;
    sort = o;
}

std::string evTableCsv(const std::vector<EvRow>& rows, const std::vector<int>& order, bool withB) {
    std::string out = withB ? "vertex,valence,curvature,alpha,in,in_status,out,out_status,in_b,in_b_status,out_b,out_b_status\n"
                            : "vertex,valence,curvature,alpha,in,in_status,out,out_status\n";
    char buf[64];
    for (const int i : order) {
        const EvRow& r = rows[std::size_t(i)];
        std::snprintf(buf, sizeof buf, "%d,%d,%s,%.6g", r.vertex, r.valence, r.unbounded ? "unbounded" : "bounded", r.alpha);
        out += buf;
        for (int k = 0; k < (withB ? 4 : 2); ++k) {
            out += ',';
            if (std::isinf(r.radius[k])) {
                out += "inf";
            } else if (!std::isnan(r.radius[k])) {
                std::snprintf(buf, sizeof buf, "%.9g", r.radius[k]);
                out += buf;
            }
            out += ',';
            if (r.status[k] >= 0) out += medialoop::toString(medialoop::SphereStatus(r.status[k]));
        }
        out += '\n';
    }
    return out;
}

}  // namespace explorer
