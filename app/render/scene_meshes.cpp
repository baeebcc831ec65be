#include "render/scene_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drape {

namespace {
// HSV (h in turns, s, v in 0..1) to RGB.
Rgb hsv(float h, float s, float v) {
    h = h - std::floor(h);
    float f = h * 6.0f;
    int i = static_cast<int>(f) % 6;
    float fr = f - std::floor(f);
    float p = v * (1 - s), q = v * (1 - s * fr), t = v * (1 - s * (1 - fr));
    switch (i) {
        case 0: return {v, t, p};
        case 1: return {q, v, p};
        case 2: return {p, v, t};
        case 3: return {p, q, v};
        case 4: return {t, p, v};
        default: return {v, p, q};
    }
}
}  // namespace

Rgb pass_color(const PassPlan& plan, int index) {
    if (index < 0 || index >= static_cast<int>(plan.passes.size())) return {0.5f, 0.5f, 0.5f};
    const Pass& p = plan.passes[index];
    // Jacobi is the one warning colour; colours avoid its red-orange hue band.
    if (p.jacobi()) return {1.0f, 0.25f, 0.05f};
    if (p.tiled()) return hsv(0.58f, 0.3f, 0.9f);  // its lines are painted by tile (tile_line_color)
    int c = p.color >= 0 ? p.color : index;
    // Golden-ratio hue steps keep neighbouring colors distinct for any count.
    float h = 0.12f + 0.8f * std::fmod(static_cast<float>(c) * 0.618034f, 1.0f);
    float v = (c / 7) % 2 == 0 ? 0.95f : 0.7f;
    return hsv(h, 0.75f, v);
}

void make_unit_sphere(int slices, int stacks, std::vector<float>& verts,
                      std::vector<unsigned>& indices) {
    verts.clear();
    indices.clear();
    const float pi = 3.14159265358979f;
    for (int j = 0; j <= stacks; ++j) {
        float th = pi * static_cast<float>(j) / static_cast<float>(stacks);
        for (int i = 0; i <= slices; ++i) {
            float ph = 2.0f * pi * static_cast<float>(i) / static_cast<float>(slices);
            float x = std::sin(th) * std::cos(ph), y = std::cos(th), z = std::sin(th) * std::sin(ph);
            verts.insert(verts.end(), {x, y, z, x, y, z});
        }
    }
    const unsigned row = static_cast<unsigned>(slices + 1);
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            unsigned a = static_cast<unsigned>(j) * row + static_cast<unsigned>(i);
            unsigned b = a + row;
            indices.insert(indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
}

std::vector<Triangle> coarse_grid_triangles(const ClothModel& model, size_t budget, int* stride) {
    if (stride) *stride = 1;
    int nx = 0, ny = 0;
    if (model.triangles.size() <= budget || std::sscanf(model.name.c_str(), "grid %dx%d", &nx, &ny) != 2 ||
        nx < 1 || ny < 1)
        return {};
    const int cols = nx + 1;
    auto id = [cols](int i, int j) { return j * cols + i; };
    if (static_cast<long long>(model.num_particles()) != static_cast<long long>(cols) * (ny + 1) ||
        model.triangles.size() != 2ull * nx * ny)
        return {};
    const Triangle& t0 = model.triangles[0];  // build_grid's first cell, to be sure of the layout
    if (t0.v[0] != id(0, 0) || t0.v[1] != id(0, 1) || t0.v[2] != id(1, 0)) return {};
    int k = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(model.triangles.size()) / budget)));
    k = std::max(k, 2);
    std::vector<Triangle> out;
    for (int j = 0; j < ny; j += k)
        for (int i = 0; i < nx; i += k) {
            const int i1 = std::min(i + k, nx), j1 = std::min(j + k, ny);
            out.push_back(Triangle{{id(i, j), id(i, j1), id(i1, j)}});
            out.push_back(Triangle{{id(i1, j), id(i, j1), id(i1, j1)}});
        }
    if (stride) *stride = k;
    return out;
}

Rgb tile_line_color(int tile, int color) {
    // The tile picks the hue, so each tile shows as a patch (golden-ratio steps: neighbouring
    // tiles, which follow each other, differ; Jacobi's red-orange band avoided as in
    // pass_color); the tile's color its brightness, so the colors show inside a patch.
    const float h = 0.12f + 0.8f * std::fmod(static_cast<float>(tile) * 0.618034f, 1.0f);
    const float v = 0.5f + 0.5f * std::fmod(static_cast<float>(color) * 0.381966f, 1.0f);
    return hsv(h, 0.8f, v);
}

std::vector<PassLine> pass_lines(const PassPlan& plan, int type, int index) {
    std::vector<PassLine> out;
    out.reserve(plan.constraints.size());
    std::vector<Rgb> colors(plan.passes.size());
    for (size_t i = 0; i < plan.passes.size(); ++i) colors[i] = pass_color(plan, static_cast<int>(i));
    std::vector<int> tile, tile_color;
    tile_colors(plan, &tile, &tile_color);
    for (size_t k = 0; k < plan.constraints.size(); ++k) {
        const DistanceConstraint& c = plan.constraints[k];
        if (type >= 0 && static_cast<int>(c.type) != type) continue;
        int pass = k < plan.pass_of.size() ? plan.pass_of[k] : -1;
        if (index >= 0 && pass != index) continue;
        Rgb rgb = pass >= 0 ? colors[static_cast<size_t>(pass)] : Rgb{0.5f, 0.5f, 0.5f};
        if (k < tile.size() && tile[k] >= 0) rgb = tile_line_color(tile[k], tile_color[k]);
        out.push_back(PassLine{c.a, c.b, {rgb.r, rgb.g, rgb.b}});
    }
    return out;
}

}  // namespace drape
