// OBJ sequences and the frame exporter (the USD stage is in usd_export.cpp).
#include "drape/export.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "drape/collider_surface.h"
#include "drape/atomic_file.h"
#include "drape/printable.h"
#include "export_usd.h"
#include "float_text.h"

namespace drape {

namespace fs = std::filesystem;

namespace {

// One mesh's OBJ lines: its vertices, normals and faces, vertex k numbered base + k.
void append_obj_mesh(std::string& text, const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
                     const std::vector<Triangle>& triangles, int base) {
    for (const Vec3& p : positions) {
        text += "v ";
        append_vec3(text, p, " ");
        text += '\n';
    }
    for (const Vec3& n : normals) {
        text += "vn ";
        append_vec3(text, n, " ");
        text += '\n';
    }
    for (const Triangle& t : triangles) {
        text += 'f';
        for (int k = 0; k < 3; ++k) {
            const std::string i = std::to_string(t.v[k] + base);
            text += ' ' + i + "//" + i;
        }
        text += '\n';
    }
}

}  // namespace

double frames_per_second(float frame_dt) {
    const double fps = 1.0 / static_cast<double>(frame_dt);
    const double whole = std::round(fps);
    return std::fabs(fps - whole) <= 1e-4 * fps ? whole : fps;
}

std::string obj_frame_name(long long frame) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "cloth_%04lld.obj", frame);
    return buf;
}

Status check_export(const ExportSpec& spec) {
    if (spec.every < 1) return Status::failure("--every must be >= 1");
    if (!spec.obj_dir.empty()) {
        Status s = check_output_folder(spec.obj_dir);
        if (!s.ok()) return Status::failure("--export-obj " + s.error);
    }
    if (!spec.usd_path.empty()) {
        const std::string& u = spec.usd_path;
        if (u.size() < 5 || u.compare(u.size() - 5, 5, ".usda") != 0)
            return Status::failure("--export-usd " + printable(u, 200) + ": drape writes text stages, name it .usda");
        // Its folder is made as the OBJ folder is, when missing.
        const std::string folder = fs::path(u).parent_path().string();
        std::error_code ec;
        Status s = folder.empty() || fs::is_directory(folder, ec) ? check_writable(u) : check_output_folder(folder);
        if (!s.ok()) return Status::failure("--export-usd " + s.error);
    }
    return Status::success();
}

Status write_obj(const std::string& path, const ClothModel& model, const std::vector<Vec3>& x,
                 const std::vector<Vec3>& normals, const std::string& comment) {
    std::string text = "# " + comment + "\no cloth\n";
    text.reserve(x.size() * 64 + model.triangles.size() * 40);
    append_obj_mesh(text, x, normals, model.triangles, 1);  // OBJ counts from 1
    return write_file_atomic(path, text);
}

namespace {

// Every solid as one OBJ object: positions, normals and triangles (OBJ indices count from 1 over
// the whole file).
Status write_solids_obj(const std::string& path, const std::vector<SurfaceMesh>& solids) {
    std::string text = "# drape: the scene's sphere, ground and colliders (static)\n";
    int base = 1;
    for (const SurfaceMesh& m : solids) {
        text += "o " + m.name + "\n";
        append_obj_mesh(text, m.positions, m.normals, m.triangles, base);
        base += static_cast<int>(m.positions.size());
    }
    return write_file_atomic(path, text);
}

}  // namespace

FrameExporter::FrameExporter(const ExportSpec& spec, const ClothModel& model, const SimParams& params)
    : spec_(spec), params_(params) {
    // What the files need: the surface, the rest shape (the ground's size) and the name; not
    // the constraints, which are most of a model's bytes.
    model_.positions = model.positions;
    model_.triangles = model.triangles;
    model_.name = model.name;
}

FrameExporter::~FrameExporter() = default;

Result<std::unique_ptr<FrameExporter>> FrameExporter::open(const ExportSpec& spec, const ClothModel& model,
                                                           const SimParams& params) {
    using R = Result<std::unique_ptr<FrameExporter>>;
    Status ok = check_export(spec);
    if (!ok.ok()) return R::failure(ok.error);
    std::unique_ptr<FrameExporter> e(new FrameExporter(spec, model, params));
    if (!spec.obj_dir.empty()) {
        Status made = make_output_folder(spec.obj_dir);
        if (!made.ok()) return R::failure("--export-obj " + made.error);
        const std::vector<SurfaceMesh> solids = scene_surfaces(model, params);
        if (!solids.empty()) {
            Status wrote = write_solids_obj((fs::path(spec.obj_dir) / kObjSolidsFile).string(), solids);
            if (!wrote.ok()) return R::failure("--export-obj " + wrote.error);
        }
    }
    if (!spec.usd_path.empty()) {
        const std::string folder = fs::path(spec.usd_path).parent_path().string();
        Status made = folder.empty() ? Status::success() : make_output_folder(folder);
        if (!made.ok()) return R::failure("--export-usd " + made.error);
        e->usd_ = std::make_unique<Usd>(spec.usd_path, e->model_, params);
        if (!e->usd_->file.ok()) return R::failure("--export-usd " + e->usd_->file.error());
    }
    return R(std::move(e));
}

Status FrameExporter::write(long long frame, const std::vector<Vec3>& x) {
    const std::vector<Vec3> n = cloth_normals(model_, x);
    if (!spec_.obj_dir.empty()) {
        char comment[160];
        std::snprintf(comment, sizeof comment, "drape: %s, frame %lld (t = %.6g s)", model_.name.c_str(), frame,
                      static_cast<double>(frame) * params_.frame_dt);
        Status s = write_obj((fs::path(spec_.obj_dir) / obj_frame_name(frame)).string(), model_, x, n, comment);
        if (!s.ok()) return s;
    }
    if (usd_) {
        Status s = usd_->add_frame(frame, x, n);
        if (!s.ok()) return s;
    }
    if (frames_ == 0) first_ = frame;
    last_ = frame;
    ++frames_;
    return Status::success();
}

Status FrameExporter::finish() {
    if (!usd_) return Status::success();
    Status s = usd_->finish(first_, last_);
    usd_.reset();
    return s;
}

}  // namespace drape
