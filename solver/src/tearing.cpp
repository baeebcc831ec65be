#include "tearing.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <map>
#include <numeric>

#include "drape/metrics.h"

namespace drape {

namespace {

// Per particle: its triangles, ascending. The model's (one CSR for all) until a split gives a
// particle its own list; copies have their own. Kept by particle (few) rather than per particle.
class Fans {
public:
    explicit Fans(const ClothModel& m) : csr_(vertex_triangles(m)) {}
    // Before any split.
    std::vector<int> original(size_t p) const {
        const int32_t* row = csr_.entries.data();
        return std::vector<int>(row + csr_.offsets[p], row + csr_.offsets[p + 1]);
    }
    std::vector<int> operator[](size_t p) const {
        const auto it = own_.find(p);
        return it == own_.end() ? original(p) : it->second;
    }
    void set(size_t p, std::vector<int> fan) { own_[p] = std::move(fan); }

private:
    Csr csr_;
    std::map<size_t, std::vector<int>> own_;
};

bool holds(const Triangle& t, int p) { return t.v[0] == p || t.v[1] == p || t.v[2] == p; }

float strain_of(const DistanceConstraint& c, const std::vector<Vec3>& x) {
    return (length(x[c.a] - x[c.b]) - c.rest) / c.rest;
}

// Stretch constraints past the threshold, most strained first, equal strains in index order.
std::vector<int> candidates(const ClothModel& m, const std::vector<Vec3>& x, float strain) {
    std::vector<int> out;
    for (int k = 0; k < m.num_constraints(); ++k) {
        const DistanceConstraint& c = m.constraints[k];
        if (c.type == ConstraintType::Stretch && c.rest > 0.0f && strain_of(c, x) > strain) out.push_back(k);
    }
    std::stable_sort(out.begin(), out.end(),
                     [&](int i, int j) { return strain_of(m.constraints[i], x) > strain_of(m.constraints[j], x); });
    return out;
}

// The cloth being torn: its triangles and fans as the splits so far left them.
class Tear {
public:
    Tear(const ClothModel& m, const std::vector<Vec3>& x)
        : x_(x), old_tris_(m.triangles), tris_(m.triangles), fans_(m), touched_(x.size(), 0) {
        source_.resize(x.size());
        std::iota(source_.begin(), source_.end(), 0);
    }

    // Split in this tear (or a copy made by it): its constraints wait for the next tear.
    bool touched(int p) const { return touched_[p] != 0; }

    // Splits particle p across the plane through it with normal x_q - x_p; false when all its
    // triangles lie on one side.
    bool split(int p, int q) {
        const std::vector<int> fan = fans_[p];
        const Vec3 n = x_[q] - x_[p];
        std::vector<char> far(fan.size());
        bool any_near = false, any_far = false;
        for (size_t i = 0; i < fan.size(); ++i) {
            const Triangle& t = tris_[fan[i]];
            const Vec3 c = (at(t.v[0]) + at(t.v[1]) + at(t.v[2])) * (1.0f / 3.0f);
            far[i] = holds(t, q) || dot(c - x_[p], n) > 0.0f;
            (far[i] ? any_far : any_near) = true;
        }
        if (!any_far || !any_near) return false;
        const std::vector<int> group = groups(p, fan, far);
        const int count = *std::max_element(group.begin(), group.end()) + 1;
        std::vector<std::vector<int>> parts(count);
        for (size_t i = 0; i < fan.size(); ++i) parts[group[i]].push_back(fan[i]);
        touched_[p] = 1;
        const int root = source_[p];
        for (int g = 1; g < count; ++g) {  // the group of p's first triangle keeps p
            const int copy = static_cast<int>(source_.size());
            source_.push_back(root);
            touched_.push_back(1);
            extra_[root].push_back(copy);
            for (int t : parts[g])
                for (int j = 0; j < 3; ++j)
                    if (tris_[t].v[j] == p) tris_[t].v[j] = copy;
            fans_.set(copy, parts[g]);
        }
        fans_.set(p, parts[0]);
        return true;
    }

    // The torn cloth: particles appended, constraints moved onto the copies.
    TearResult finish(const ClothModel& m, int splits) const {
        TearResult r;
        r.splits = splits;
        r.source = source_;
        r.copies.assign(m.positions.size(), 1);
        for (const auto& [p, made] : extra_) r.copies[p] = 1 + static_cast<int>(made.size());
        r.model.name = m.name;
        r.model.positions = carry(m.positions, r);
        if (!m.start.empty()) r.model.start = carry(m.start, r);
        r.model.inv_mass = carry_inverse_masses(m.inv_mass, r);
        r.model.unit_masses = m.mass_units();  // the copies share their particle's mass
        r.model.triangles = tris_;
        r.model.constraints.reserve(m.constraints.size() + m.constraints.size() / 64 + 64);  // room for the seam's copies
        r.origin.reserve(r.model.constraints.capacity());
        std::vector<char> near(m.positions.size(), 0);  // split, or next to a split particle
        for (const auto& entry : extra_) {  // p and the particles sharing a triangle with it
            near[entry.first] = 1;
            for (int t : fans_.original(entry.first))
                for (int j = 0; j < 3; ++j) near[old_tris_[t].v[j]] = 1;
        }
        std::vector<char> changed(r.source.size(), 0);
        move_constraints(m, near, r, changed);
        for (size_t i = 0; i < changed.size(); ++i)
            if (changed[i]) r.changed.push_back(static_cast<int>(i));
        return r;
    }

private:
    // The constraints onto the torn cloth, their origins and the particles they changed: the runs
    // near no split copied as they are (most of the cloth), the others moved (move_constraint).
    void move_constraints(const ClothModel& m, const std::vector<char>& near, TearResult& r,
                          std::vector<char>& changed) const {
        std::vector<DistanceConstraint>& out = r.model.constraints;
        const size_t count = m.constraints.size();
        for (size_t k = 0; k < count; ++k) {
            size_t j = k;
            while (j < count && !near[m.constraints[j].a] && !near[m.constraints[j].b]) ++j;
            out.insert(out.end(), m.constraints.begin() + k, m.constraints.begin() + j);
            r.origin.resize(r.origin.size() + (j - k));
            std::iota(r.origin.end() - static_cast<std::ptrdiff_t>(j - k), r.origin.end(), static_cast<int>(k));
            k = j;
            if (k == count) break;
            const DistanceConstraint& c = m.constraints[k];
            const size_t first = out.size();
            move_constraint(c, near, out);
            while (r.origin.size() < out.size()) r.origin.push_back(static_cast<int>(k));
            changed[c.a] = changed[c.b] = 1;
            for (size_t i = first; i < out.size(); ++i) changed[out[i].a] = changed[out[i].b] = 1;
        }
    }

    // Per triangle of p's fan: its group, the edge-connected runs of one side, numbered in order
    // of their first triangle.
    std::vector<int> groups(int p, const std::vector<int>& fan, const std::vector<char>& far) const {
        std::vector<int> group(fan.size(), -1);
        int next = 0;
        for (size_t s = 0; s < fan.size(); ++s) {
            if (group[s] >= 0) continue;
            group[s] = next;
            std::vector<size_t> stack{s};
            while (!stack.empty()) {
                const size_t i = stack.back();
                stack.pop_back();
                for (size_t j = 0; j < fan.size(); ++j)
                    if (group[j] < 0 && far[j] == far[i] && share_edge(tris_[fan[i]], tris_[fan[j]], p)) {
                        group[j] = next;
                        stack.push_back(j);
                    }
            }
            ++next;
        }
        return group;
    }

    // Particle p (of the cloth before the tear) and its copies.
    std::vector<int> copies(int p) const {
        std::vector<int> out{p};
        const auto it = extra_.find(p);
        if (it != extra_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
        return out;
    }

    // Where particle i is: a copy made in this tear is where its source is.
    Vec3 at(int i) const { return x_[source_[i]]; }

    static bool share_edge(const Triangle& a, const Triangle& b, int p) {
        for (int i = 0; i < 3; ++i)
            if (a.v[i] != p && holds(b, a.v[i])) return true;
        return false;
    }

    // The particles sharing a triangle with p (p's neighbours in the triangles).
    static std::vector<int> neighbours(const std::vector<int>& fan, const std::vector<Triangle>& tris, int p) {
        std::vector<int> out;
        for (int t : fan)
            for (int j = 0; j < 3; ++j)
                if (tris[t].v[j] != p) out.push_back(tris[t].v[j]);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    static int common_count(const std::vector<int>& na, const std::vector<int>& nb) {  // both ascending
        int count = 0;
        for (size_t i = 0, j = 0; i < na.size() && j < nb.size();) {
            if (na[i] < nb[j]) ++i;
            else if (nb[j] < na[i]) ++j;
            else ++count, ++i, ++j;
        }
        return count;
    }

    // Constraints near no split (neither end split nor next to a split particle) stay as they
    // are; the others are moved onto the copies as the header says. Off the edges the pair of
    // copies sharing the most neighbours is the one on the same side (a shear beside the tear
    // reaches the crack's tip from both sides, but shares two neighbours only with its own).
    void move_constraint(const DistanceConstraint& c, const std::vector<char>& near,
                         std::vector<DistanceConstraint>& out) const {
        if (!near[c.a] && !near[c.b]) {
            out.push_back(c);
            return;
        }
        const std::vector<int>& old_a = neighbours_before(c.a);
        const std::vector<int>& old_b = neighbours_before(c.b);
        const bool edge = std::binary_search(old_a.begin(), old_a.end(), c.b);
        const std::vector<int> as = copies(c.a), bs = copies(c.b);
        if ((edge && !extra_.count(c.a) && !extra_.count(c.b)) || (!edge && common_count(old_a, old_b) == 0)) {
            out.push_back(c);  // an edge between unsplit particles; or not a neighbour's neighbour
            return;
        }
        int best_a = -1, best_b = -1, best = 0;
        for (int a : as) {
            const std::vector<int>& na = neighbours_now(a);
            for (int b : bs) {
                if (edge) {
                    if (std::binary_search(na.begin(), na.end(), b)) out.push_back(DistanceConstraint{a, b, c.rest, c.type});
                    continue;
                }
                const int shared = common_count(na, neighbours_now(b));
                if (shared > best) { best = shared; best_a = a; best_b = b; }
            }
        }
        if (best > 0) out.push_back(DistanceConstraint{best_a, best_b, c.rest, c.type});  // none: it spanned the tear
    }

    // Particle p's neighbours before the tear and after it, each made once (a particle near a
    // split has a dozen constraints, each asking for both ends').
    const std::vector<int>& neighbours_before(int p) const {
        auto it = before_.find(p);
        if (it == before_.end()) it = before_.emplace(p, neighbours(fans_.original(p), old_tris_, p)).first;
        return it->second;
    }
    const std::vector<int>& neighbours_now(int p) const {
        auto it = now_.find(p);
        if (it == now_.end()) it = now_.emplace(p, neighbours(fans_[p], tris_, p)).first;
        return it->second;
    }

    const std::vector<Vec3>& x_;
    const std::vector<Triangle>& old_tris_;  // before the tear
    std::vector<Triangle> tris_;
    Fans fans_;
    std::map<int, std::vector<int>> extra_;  // old particles split in this tear: their copies
    std::vector<int> source_;
    std::vector<char> touched_;
    mutable std::map<int, std::vector<int>> before_, now_;  // neighbours_before, neighbours_now
};

}  // namespace

std::vector<float> carry_inverse_masses(const std::vector<float>& inv_mass, const TearResult& tear) {
    std::vector<float> out(tear.source.size());
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = inv_mass[tear.source[i]] * static_cast<float>(tear.copies[tear.source[i]]);
    return out;
}

Csr torn_vertex_triangles(const Csr& old, const std::vector<Triangle>& tris, const std::vector<int>& source) {
    const int n = static_cast<int>(source.size()), old_n = static_cast<int>(old.offsets.size()) - 1;
    std::vector<char> split(n, 0);  // split, or a copy: its row made again
    for (int i = old_n; i < n; ++i) split[i] = split[source[i]] = 1;
    Csr out;
    out.offsets.assign(n + 1, 0);
    out.entries.reserve(old.entries.size());
    for (int i = 0; i < n;) {
        if (split[i]) {
            const int s = source[i];
            for (int e = old.offsets[s]; e < old.offsets[s + 1]; ++e)
                if (holds(tris[old.entries[e]], i)) out.entries.push_back(old.entries[e]);
            out.offsets[++i] = static_cast<int32_t>(out.entries.size());
            continue;
        }
        int j = i;  // a run of kept rows, copied at once
        while (j < n && !split[j]) ++j;
        const int32_t shift = static_cast<int32_t>(out.entries.size()) - old.offsets[i];
        out.entries.insert(out.entries.end(), old.entries.begin() + old.offsets[i], old.entries.begin() + old.offsets[j]);
        for (; i < j; ++i) out.offsets[i + 1] = old.offsets[i + 1] + shift;
    }
    return out;
}

Coloring carry_coloring(const Coloring& old, const TearResult& tear) {
    const std::vector<DistanceConstraint>& cons = tear.model.constraints;
    Coloring c;
    c.color.assign(cons.size(), -1);
    std::vector<uint64_t> used(tear.model.positions.size(), 0);  // per particle: its colors
    std::vector<size_t> second;
    for (size_t i = 0; i < cons.size(); ++i) {
        if (i > 0 && tear.origin[i] == tear.origin[i - 1]) {
            second.push_back(i);
            continue;
        }
        const int color = old.color[tear.origin[i]];
        if (color < 0 || color >= 64) return {};
        c.color[i] = color;
        used[cons[i].a] |= uint64_t{1} << color;
        used[cons[i].b] |= uint64_t{1} << color;
    }
    for (size_t i : second) {
        const uint64_t taken = used[cons[i].a] | used[cons[i].b];
        if (~taken == 0) return {};
        int color = 0;
        while (taken >> color & 1) ++color;
        c.color[i] = color;
        used[cons[i].a] |= uint64_t{1} << color;
        used[cons[i].b] |= uint64_t{1} << color;
    }
    uint64_t in_use = 0;  // the colors in use, renumbered in order (where one emptied)
    for (uint64_t u : used) in_use |= u;
    std::vector<int> renumber(64, -1);
    for (int color = 0; color < 64; ++color)
        if (in_use >> color & 1) renumber[color] = c.num_colors++;
    const uint64_t first = c.num_colors == 64 ? ~uint64_t{0} : (uint64_t{1} << c.num_colors) - 1;
    if (in_use != first)  // a color in between emptied
        for (int& color : c.color) color = renumber[color];
    c.order = old.order;
    return c;
}

int cloth_pieces(const ClothModel& m) {
    std::vector<int> root(m.positions.size());
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](int i) {
        while (root[i] != i) i = root[i] = root[root[i]];
        return i;
    };
    std::vector<char> used(m.positions.size(), 0);
    for (const Triangle& t : m.triangles)
        for (int j = 0; j < 3; ++j) {
            used[t.v[j]] = 1;
            root[find(t.v[j])] = find(t.v[(j + 1) % 3]);
        }
    int pieces = 0;
    for (size_t i = 0; i < used.size(); ++i) pieces += used[i] && find(static_cast<int>(i)) == static_cast<int>(i);
    return pieces;
}

TearResult tear_cloth(const ClothModel& m, const std::vector<Vec3>& x, float strain) {
    if (!(strain > 0.0f) || x.size() != m.positions.size()) return {};
    const std::vector<int> over = candidates(m, x, strain);
    if (over.empty()) return {};
    Tear tear(m, x);
    int splits = 0;
    for (int k : over) {
        const DistanceConstraint& c = m.constraints[k];
        if (tear.touched(c.a) || tear.touched(c.b)) continue;
        if (tear.split(c.a, c.b) || tear.split(c.b, c.a)) ++splits;
    }
    if (splits == 0) return {};
    return tear.finish(m, splits);
}

}  // namespace drape
