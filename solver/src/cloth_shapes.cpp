// Starting shapes of a scene's cloth beyond "flat as built": an accordion fold (start
// positions only; the rest shape stays flat) and copies of the cloth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "drape/cloth_spec.h"
#include "drape/tunables.h"

namespace drape {

namespace {

// Mean rest length of the stretch constraints (of all, if none are stretch): the length of
// the fold's straight pieces.
double mean_edge(const ClothModel& m) {
    double sum = 0.0;
    long long n = 0;
    for (int pass = 0; pass < 2 && n == 0; ++pass)
        for (const DistanceConstraint& c : m.constraints)
            if (pass == 1 || c.type == ConstraintType::Stretch) {
                sum += c.rest;
                ++n;
            }
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

struct Point2 {
    double x = 0.0, y = 0.0;
};

// The folded centre line as a polyline of `segments` pieces of length `seg`: panels alternately
// along +x and -x, joined by half turns of `arc` pieces that climb one layer each. Heading of
// piece j of a half turn: (j + 1/2) pi / arc from the panel's direction, so the turn rises
// seg / sin(pi / (2 arc)) and ends straight above where it started.
std::vector<Point2> fold_line(int segments, int folds, int arc, int panel, double seg) {
    const double pi = 3.14159265358979323846;
    std::vector<Point2> p(1);
    auto piece = [&](double heading) {
        p.push_back(Point2{p.back().x + seg * std::cos(heading), p.back().y + seg * std::sin(heading)});
    };
    for (int k = 0; k <= folds; ++k) {
        const bool forward = k % 2 == 0;
        const int len = k == folds ? segments - static_cast<int>(p.size() - 1) : panel;
        for (int j = 0; j < len; ++j) piece(forward ? 0.0 : pi);
        if (k == folds) break;
        for (int j = 0; j < arc; ++j) {
            const double turn = (j + 0.5) * pi / arc;
            piece(forward ? turn : pi - turn);
        }
    }
    return p;
}

}  // namespace

Status fold_cloth(ClothModel& model, const FoldSpec& spec) {
    if (spec.folds == 0) return Status::success();
    if (spec.folds < 0 || spec.folds > kMaxFolds)
        return Status::failure("folds must be in 0.." + std::to_string(kMaxFolds));
    if (!std::isfinite(spec.gap) || !(spec.gap > 0.0f)) return Status::failure("the fold gap must be a finite number > 0 (m)");
    if (model.positions.empty()) return Status::failure("the cloth has no particles");
    float xmin = model.positions[0].x, xmax = xmin, ymin = model.positions[0].y, ymax = ymin;
    for (const Vec3& q : model.positions) {
        xmin = std::min(xmin, q.x);
        xmax = std::max(xmax, q.x);
        ymin = std::min(ymin, q.y);
        ymax = std::max(ymax, q.y);
    }
    const double seg = mean_edge(model);
    if (!(seg > 0.0)) return Status::failure("a cloth without edges cannot be folded");
    if (ymax - ymin > 1e-3 * seg) return Status::failure("a folded start needs a cloth lying flat (in the x-z plane)");
    const double width = static_cast<double>(xmax) - xmin;
    const int segments = std::max(1, static_cast<int>(std::lround(width / seg)));
    // Pieces per half turn for the asked gap (at least one: a single piece straight up).
    const double pi = 3.14159265358979323846;
    const double ratio = std::min(1.0, seg / static_cast<double>(spec.gap));
    const int arc = std::max(1, static_cast<int>(std::lround(pi / (2.0 * std::asin(ratio)))));
    const int panel = (segments - spec.folds * arc) / (spec.folds + 1);
    if (panel < 1) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%d folds %g m apart do not fit in a cloth %.3g m wide", spec.folds,
                      static_cast<double>(spec.gap), width);
        return Status::failure(buf);
    }
    const std::vector<Point2> line = fold_line(segments, spec.folds, arc, panel, seg);
    double lo = line[0].x, hi = lo;
    for (const Point2& q : line) {
        lo = std::min(lo, q.x);
        hi = std::max(hi, q.x);
    }
    // The folded cloth keeps the flat one's centre (in x) and its height (the bottom layer).
    const double shift = 0.5 * (static_cast<double>(xmin) + xmax) - 0.5 * (lo + hi);
    model.start.resize(model.positions.size());
    for (size_t i = 0; i < model.positions.size(); ++i) {
        const Vec3 r = model.positions[i];
        const double t = (static_cast<double>(r.x) - xmin) / seg;
        const int k = std::clamp(static_cast<int>(std::floor(t)), 0, segments - 1);
        const double f = t - k;
        const Point2 a = line[static_cast<size_t>(k)], b = line[static_cast<size_t>(k) + 1];
        model.start[i] = Vec3{static_cast<float>(a.x + (b.x - a.x) * f + shift),
                              static_cast<float>(r.y + a.y + (b.y - a.y) * f), r.z};
    }
    return Status::success();
}

Status copy_cloth(ClothModel& model, const CopySpec& spec) {
    if (spec.count < 1 || spec.count > kMaxCopies)
        return Status::failure("the number of cloths must be in 1.." + std::to_string(kMaxCopies));
    if (!std::isfinite(spec.offset.x) || !std::isfinite(spec.offset.y) || !std::isfinite(spec.offset.z) ||
        !std::isfinite(spec.turn_deg))
        return Status::failure("the copies' offset and turn must be finite");
    if (spec.count == 1) return Status::success();
    const long long n = model.num_particles();
    if (n * spec.count > kMaxParticles)
        return Status::failure(std::to_string(spec.count) + " cloths of " + std::to_string(n) +
                               " particles are above the limit of " + std::to_string(kMaxParticles));
    Vec3 lo = model.positions.empty() ? Vec3{} : model.positions[0], hi = lo;
    for (const Vec3& q : model.positions) {
        lo = Vec3{std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
        hi = Vec3{std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    const double cx = 0.5 * (static_cast<double>(lo.x) + hi.x), cz = 0.5 * (static_cast<double>(lo.z) + hi.z);
    const ClothModel one = model;
    for (int k = 1; k < spec.count; ++k) {
        const double a = k * static_cast<double>(spec.turn_deg) * 3.14159265358979323846 / 180.0;
        const double c = std::cos(a), s = std::sin(a);
        auto place = [&](Vec3 q) {
            const double dx = q.x - cx, dz = q.z - cz;
            return Vec3{static_cast<float>(cx + c * dx - s * dz + k * static_cast<double>(spec.offset.x)),
                        static_cast<float>(q.y + k * static_cast<double>(spec.offset.y)),
                        static_cast<float>(cz + s * dx + c * dz + k * static_cast<double>(spec.offset.z))};
        };
        const int32_t base = static_cast<int32_t>(k * n);
        for (const Vec3& q : one.positions) model.positions.push_back(place(q));
        for (const Vec3& q : one.start) model.start.push_back(place(q));
        model.inv_mass.insert(model.inv_mass.end(), one.inv_mass.begin(), one.inv_mass.end());
        for (DistanceConstraint d : one.constraints) {
            d.a += base;
            d.b += base;
            model.constraints.push_back(d);
        }
        for (Triangle t : one.triangles) {
            for (int32_t& v : t.v) v += base;
            model.triangles.push_back(t);
        }
    }
    model.name = std::to_string(spec.count) + " x " + one.name;
    return Status::success();
}

}  // namespace drape
