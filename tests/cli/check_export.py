#!/usr/bin/env python3
"""End-to-end checks of what drape writes, read back with the formats' own readers: USD stages
with Pixar's usd-core, videos with ffprobe, images by their signatures; scene-file replays;
Ctrl-C with a real SIGINT; the progress line on a pipe and on a terminal (a pty).
Environment: DRAPE_BIN, DRAPE_ASSETS. Exit 77 (skip) where usd-core is missing."""
import json, os, pty, select, shutil, signal, struct, subprocess, sys, tempfile, time

try:
    from pxr import Gf, Usd, UsdGeom, UsdValidation
except ImportError:
    print("SKIP: usd-core is not installed in this Python (scripts/setup.sh puts it in .venv)")
    sys.exit(77)

BIN = os.environ["DRAPE_BIN"]
ASSETS = os.environ["DRAPE_ASSETS"]
TMP = tempfile.mkdtemp(prefix="drape_export_")
passed, failed = 0, 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what)


def drape(*args, ok=True, **kw):
    r = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True, **kw)
    if ok and r.returncode != 0:
        print("FAIL: drape", *args, "exited", r.returncode, r.stderr)
    return r


def report(*args):
    r = drape("run", *args, "--json")
    return json.loads(r.stdout) if r.returncode == 0 else {}


def fnv1a(points):
    """drape's state_hash: 64-bit FNV-1a over the float32 bytes of the positions."""
    h = 1469598103934665603
    for b in b"".join(struct.pack("<3f", *p) for p in points):
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


def validator_errors(stage):
    ctx = UsdValidation.ValidationContext(UsdValidation.ValidationRegistry().GetOrLoadAllValidators())
    return [e.GetMessage() for e in ctx.Validate(stage)]


def check_stage(path, r, every, sphere=True, ground=True):
    """The stage of run report `r`: time range, samples, counts, colliders, the last sample's bits."""
    stage = Usd.Stage.Open(path)
    check(stage is not None, f"{path} opens")
    if stage is None:
        return
    x = r["exported"]
    check(stage.GetStartTimeCode() == x["first_frame"] == every, f"start time {stage.GetStartTimeCode()}")
    check(stage.GetEndTimeCode() == x["last_frame"] == r["frames"] // every * every, f"end time {stage.GetEndTimeCode()}")
    fps = round(1 / r["dt"])
    check(stage.GetTimeCodesPerSecond() == fps and stage.GetFramesPerSecond() == fps, "frame rate")
    check(UsdGeom.GetStageUpAxis(stage) == "Y" and UsdGeom.GetStageMetersPerUnit(stage) == 1, "up axis, metres")
    mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/World/Cloth"))
    check(bool(mesh), "/World/Cloth is a Mesh")
    times = mesh.GetPointsAttr().GetTimeSamples()
    want = list(range(every, r["frames"] + 1, every))
    check(times == want and x["frames"] == len(want), f"points samples {times} want {want}")
    check(mesh.GetNormalsAttr().GetTimeSamples() == want, "normals samples")
    check(mesh.GetExtentAttr().GetTimeSamples() == want, "extent samples")
    check(mesh.GetNormalsInterpolation() == "vertex", "vertex normals")
    last = mesh.GetPointsAttr().Get(want[-1])
    check(len(last) == r["particles"], f"{len(last)} points, {r['particles']} particles")
    check(len(mesh.GetNormalsAttr().Get(want[-1])) == r["particles"], "one normal per point")
    counts = mesh.GetFaceVertexCountsAttr().Get()
    check(set(counts) == {3} and len(mesh.GetFaceVertexIndicesAttr().Get()) == 3 * len(counts), "triangles")
    if x["last_frame"] == r["frames"]:  # the report's hash is of the last frame simulated
        check(fnv1a(last) == r["state_hash"], "the last sample's points are the simulation's state, bit for bit")
    lo, hi = mesh.GetExtentAttr().Get(want[-1])
    check(all(lo[k] == min(p[k] for p in last) and hi[k] == max(p[k] for p in last) for k in range(3)), "extent")
    sph = stage.GetPrimAtPath("/World/Sphere")
    check(bool(sph) == sphere, f"sphere prim {'present' if sphere else 'absent'}")
    if sphere and sph:
        check(UsdGeom.Sphere(sph).GetRadiusAttr().Get() == 0.5, "sphere radius")
        m = UsdGeom.Xformable(sph).ComputeLocalToWorldTransform(0)
        check(tuple(m.ExtractTranslation()) == (0, 1.5, 0), "sphere centre")
    check(bool(stage.GetPrimAtPath("/World/Ground")) == ground, "ground prim")
    check(validator_errors(stage) == [], f"USD validators: {validator_errors(stage)}")


def test_usd_export():
    d = os.path.join(TMP, "usd")
    os.makedirs(d)
    r = report("--grid", "20", "--spacing", "0.1", "--frames", 24, "--every", 4, "--backend", "serial",
               "--export-usd", f"{d}/grid.usda", "--export-obj", f"{d}/obj")
    if r:
        check_stage(f"{d}/grid.usda", r, 4)
    # 26 frames every 4: frames 4 .. 24, named so that sequence imports find them.
    r = report("--grid", "6", "--frames", 26, "--every", 4, "--export-obj", f"{d}/obj26")
    names = sorted(os.listdir(f"{d}/obj26")) if r else []
    check(names == ["cloth_%04d.obj" % f for f in range(4, 25, 4)] + ["colliders.obj"], f"OBJ names {names}")
    r = report("--scene", f"{ASSETS}/scenes/mesh_on_sphere.json", "--frames", 6, "--every", 3, "--backend", "omp",
               "--export-usd", f"{d}/mesh.usda")
    if r:
        check_stage(f"{d}/mesh.usda", r, 3)
    r = report("--grid", "8", "--spacing", "0.1", "--no-sphere", "--frames", 2, "--export-usd", f"{d}/bare.usda")
    if r:
        check_stage(f"{d}/bare.usda", r, 1, sphere=False)
    check(not [n for n in os.listdir(d) if ".tmp." in n], "no temporary files left")


def obj_objects(path):
    """The objects of an OBJ file: name -> the set of the vertex positions its faces use."""
    objects, verts, name = {}, [], None
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "o":
            name = w[1]
            objects[name] = set()
        elif w[0] == "v":
            verts.append(tuple(float(x) for x in w[1:4]))
        elif w[0] == "f":
            for c in w[1:]:
                objects[name].add(verts[int(c.split("/")[0]) - 1])
    return objects


def world_points(prim, points):
    m = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(0)
    return {tuple(m.Transform(Gf.Vec3d(*p))) for p in points}


def same_points(a, b, tol=1e-5):
    """Each point of either set within tol (m) of one of the other: float rounding apart, the same."""
    near = lambda p, q: max(abs(x - y) for x, y in zip(p, q)) <= tol
    return bool(a) and bool(b) and all(any(near(p, q) for q in b) for p in a) and all(any(near(q, p) for p in a) for q in b)


def check_colliders(usd, obj):
    """Every collider is a prim of its kind under /World/Colliders, placed where the OBJ export
    (the solver's own surfaces) has it: the Cube's corners, the Capsule's ends, the Mesh's points."""
    stage = Usd.Stage.Open(usd)
    objs = obj_objects(obj)
    # --collider's meshes come first, then --box, then --capsule.
    check(set(objs) == {"Sphere", "Ground", "Mesh_1", "Box_2", "Capsule_3"}, f"OBJ objects {sorted(objs)}")
    box = stage.GetPrimAtPath("/World/Colliders/Box_2")
    if not box:
        check(False, "no /World/Colliders/Box_2")
        return
    check(box.IsA(UsdGeom.Cube) and UsdGeom.Cube(box).GetSizeAttr().Get() == 2, "the box is a Cube of size 2")
    corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    check(same_points(world_points(box, corners), objs.get("Box_2", set())), "the Cube's corners are the box's")
    cap = stage.GetPrimAtPath("/World/Colliders/Capsule_3")
    check(cap.IsA(UsdGeom.Capsule), "the capsule is a Capsule")
    if cap.IsA(UsdGeom.Capsule):
        c = UsdGeom.Capsule(cap)
        h = c.GetHeightAttr().Get()
        ends = world_points(cap, [(0, -h / 2, 0), (0, h / 2, 0)])
        check(same_points(ends, {(-1.0, 0.2, 0.0), (1.0, 0.5, 0.1)}) and abs(c.GetRadiusAttr().Get() - 0.07) < 1e-7,
              f"the Capsule's segment ends {ends}")
    mesh = stage.GetPrimAtPath("/World/Colliders/Mesh_1")
    check(mesh.IsA(UsdGeom.Mesh), "the mesh collider is a Mesh")
    if mesh.IsA(UsdGeom.Mesh):
        pts = UsdGeom.Mesh(mesh).GetPointsAttr().Get()
        check(same_points(world_points(mesh, pts), objs.get("Mesh_1", set())), "the Mesh's points are where the collider is")
    check(abs(UsdGeom.Sphere(stage.GetPrimAtPath("/World/Sphere")).GetRadiusAttr().Get() - 0.5) < 1e-9, "sphere")


def test_colliders():
    d = os.path.join(TMP, "colliders")
    os.makedirs(d)
    r = report("--grid", "10", "--spacing", "0.1", "--frames", 2, "--backend", "serial",
               "--box", "0.5,0.3,0.2,0.3,0.2,0.1,10,30,12.5", "--capsule", "-1,0.2,0,1,0.5,0.1,0.07",
               "--collider", f"{ASSETS}/colliders/table.obj",
               "--export-usd", f"{d}/c.usda", "--export-obj", f"{d}/obj")
    if r:
        check_stage(f"{d}/c.usda", r, 1)
        check_colliders(f"{d}/c.usda", f"{d}/obj/colliders.obj")


def test_replay():
    """A report's scene_file, fed back with --scene, gives the same state."""
    d = os.path.join(TMP, "replay")
    os.makedirs(d)
    runs = [["--grid", "10x14", "--spacing", "0.08", "--pins", "corners", "--mode", "coloring", "--substeps", 12,
             "--dt", "0.02", "--jacobi-scale", "0.3", "--backend", "serial"],
            ["--scene", f"{ASSETS}/scenes/flag.json", "--backend", "omp"],
            ["--scene", f"{ASSETS}/scenes/mesh_on_sphere.json", "--mode", "jacobi", "--backend", "serial"]]
    for i, args in enumerate(runs):
        a = report(*args, "--frames", 20)
        if not a:
            continue
        path = os.path.join(d, f"scene{i}.json")
        with open(path, "w") as f:
            json.dump(a["scene_file"], f)
        b = report("--scene", path, "--frames", 20)
        check(b and b["state_hash"] == a["state_hash"], f"replay {args}: {a.get('state_hash')} vs {b.get('state_hash')}")
        check(b and b["scene_file"] == a["scene_file"], f"replay {args}: the same scene reported")


def test_interrupt():
    d = os.path.join(TMP, "interrupt")
    os.makedirs(d)
    p = subprocess.Popen([BIN, "run", "--grid", "30", "--spacing", "0.1", "--frames", "1000000", "--every", "2",
                          "--backend", "serial", "--export-obj", f"{d}/obj", "--export-usd", f"{d}/c.usda", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while time.time() - t0 < 60 and len(os.listdir(f"{d}/obj") if os.path.isdir(f"{d}/obj") else []) < 4:
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        check(False, "drape run did not stop after SIGINT")
        return
    check(p.returncode == 130, f"exit {p.returncode} after SIGINT, want 130: {err}")
    check("interrupted at frame" in err, f"stderr says interrupted: {err}")
    try:
        r = json.loads(out)
    except ValueError:
        check(False, f"no JSON report after SIGINT: {out!r}")
        return
    check(r["interrupted"] is True and 3 * 2 <= r["frames"] < 1000000, f"interrupted report: {r['frames']} frames")
    check(r["exported"]["last_frame"] == r["frames"] // 2 * 2, "exported up to the last frame done")
    check_stage(f"{d}/c.usda", r, 2)
    check(len(os.listdir(f"{d}/obj")) == r["exported"]["frames"] + 1, "one OBJ per exported frame, and the colliders")
    check(not [n for n in os.listdir(d) if ".tmp." in n], "no temporary files left")


def read_pty(args, timeout=120):
    """Runs drape with stderr on a pseudo-terminal; returns (exit code, stderr bytes)."""
    master, slave = pty.openpty()
    p = subprocess.Popen([BIN, *map(str, args)], stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    data = b""
    t0 = time.time()
    while time.time() - t0 < timeout:
        ready, _, _ = select.select([master], [], [], 0.2)
        if ready:
            try:
                chunk = os.read(master, 65536)
            except OSError:
                break
            if not chunk:
                break
            data += chunk
        elif p.poll() is not None:
            break
    os.close(master)
    return p.wait(), data


def test_progress():
    """A run longer than 2 s shows progress; shorter ones and --quiet do not."""
    long_run = ["run", "--grid", "60", "--spacing", "0.05", "--backend", "serial", "--mode", "jacobi", "--frames", 700]
    t0 = time.time()
    r = drape(*long_run)
    took = time.time() - t0
    lines = [l for l in r.stderr.splitlines() if l.startswith("drape run: frame ")]
    if took > 3.0:  # a faster machine may finish within the 2 s; then nothing is due
        check(len(lines) >= 1 and "ms/frame" in lines[0] and "left" in lines[0], f"progress lines: {r.stderr}")
        check("\r" not in r.stderr, "plain lines on a pipe")
    q = drape(*long_run, "--quiet")
    check("drape run: frame" not in q.stderr, f"--quiet prints no progress: {q.stderr}")
    s = drape("run", "--grid", 6, "--frames", 3)
    check("drape run: frame" not in s.stderr, "a short run prints no progress")
    t0 = time.time()
    rc, err = read_pty(long_run)
    if time.time() - t0 > 3.0:
        check(rc == 0 and b"\r" in err and b"drape run: frame " in err, f"progress redrawn on a terminal: {err[:200]!r}")
        check(err.count(b"\n") <= 2, "on a terminal the progress stays on one line")


PNG = b"\x89PNG\r\n\x1a\n"


def test_shot():
    """Sequences, videos (ffprobe) and JPEG by name, where drape has its off-screen renderer."""
    d = os.path.join(TMP, "shot")
    os.makedirs(d)
    probe = drape("shot", "--grid", 4, "--frames", 1, "--out", f"{d}/probe.png", ok=False)
    if "without the viewer" in probe.stderr:
        print("skip test_shot: drape was built without the viewer")
        return
    base = ["shot", "--grid", 20, "--spacing", "0.2", "--backend", "serial", "--size", "96x64", "-q"]
    video = shutil.which("ffmpeg") and shutil.which("ffprobe")
    r = drape(*base, "--frames", 30, "--every", 5, "--out", f"{d}/seq/", *(["--video", f"{d}/v.mp4"] if video else []))
    names = sorted(os.listdir(f"{d}/seq")) if r.returncode == 0 else []
    check(names == ["frame_%04d.png" % f for f in range(5, 31, 5)], f"sequence names {names}")
    images = [open(os.path.join(d, "seq", n), "rb").read() for n in names]
    check(all(i.startswith(PNG) for i in images), "sequence frames are PNG")
    check(len(set(images)) == len(images), "the cloth moves from frame to frame")
    if video:
        p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                            "stream=nb_read_frames,width,height,r_frame_rate", "-of", "json", f"{d}/v.mp4"],
                           capture_output=True, text=True)
        st = json.loads(p.stdout)["streams"][0] if p.returncode == 0 else {}
        check(st.get("nb_read_frames") == "6", f"video has N/K = 30/5 frames: {st}")
        check(st.get("width") == 96 and st.get("height") == 64, f"video size {st}")
        check(st.get("r_frame_rate") == "12/1", f"video plays in real time (60/5 fps): {st}")
        # An odd size is padded to even sides, which H.264 in yuv420p needs.
        r = drape(*base[:-3], "--size", "95x63", "-q", "--frames", 4, "--every", 2, "--video", f"{d}/odd.mkv")
        check(r.returncode == 0 and os.path.getsize(f"{d}/odd.mkv") > 0, f"odd-size video: {r.stderr}")
    else:
        print("note: ffmpeg/ffprobe not installed: the video checks did not run")
    # What it says it wrote: the recorded frames and, apart, the frames simulated.
    r = drape(*base[:-1], "--frames", 8, "--every", 4, "--out", f"{d}/said/")
    check(r.returncode == 0 and "wrote 2 frames (every 4)" in r.stdout and "8 frames simulated" in r.stdout,
          f"shot says what it wrote: {r.stdout}")
    if video:  # a video without --size: the window's 1280x720
        r = drape("shot", "--grid", 4, "--frames", 2, "--backend", "serial", "-q", "--video", f"{d}/default.mp4")
        p = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=width,height",
                            "-of", "csv=p=0", f"{d}/default.mp4"], capture_output=True, text=True)
        check(r.returncode == 0 and p.stdout.strip() == "1280,720", f"default video size: {p.stdout.strip()} {r.stderr}")
    r = drape(*base, "--frames", 3, "--out", f"{d}/last.jpg")
    data = open(f"{d}/last.jpg", "rb").read() if r.returncode == 0 else b""
    check(data.startswith(b"\xff\xd8\xff") and not data.startswith(PNG), "a .jpg holds JPEG")
    r = drape(*base, "--frames", 3, "--out", f"{d}/last.JPEG")
    check(r.returncode == 0 and open(f"{d}/last.JPEG", "rb").read(3) == b"\xff\xd8\xff", "a .JPEG holds JPEG")
    check(not [n for n in os.listdir(d) if ".tmp." in n], "no temporary files left")
    if video:  # Ctrl-C: the frames so far, and a video that holds each of them
        p = subprocess.Popen([BIN, *map(str, base), "--frames", "100000", "--out", f"{d}/int/", "--video", f"{d}/int.mp4"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        t0 = time.time()
        while time.time() - t0 < 60 and len(os.listdir(f"{d}/int") if os.path.isdir(f"{d}/int") else []) < 3:
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        try:
            _, err = p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()
            check(False, "drape shot did not stop after SIGINT")
            return
        check(p.returncode == 130 and "interrupted at frame" in err, f"shot after SIGINT: exit {p.returncode}: {err}")
        q = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                            "stream=nb_read_frames", "-of", "csv=p=0", f"{d}/int.mp4"], capture_output=True, text=True)
        pngs = len(os.listdir(f"{d}/int"))
        check(q.returncode == 0 and q.stdout.strip() == str(pngs), f"interrupted video: {q.stdout.strip()} frames, {pngs} images")


def main():
    for t in [test_usd_export, test_colliders, test_replay, test_interrupt, test_progress, test_shot]:
        before = failed
        t()
        print(("ok   " if failed == before else "FAIL ") + t.__name__)
    shutil.rmtree(TMP, ignore_errors=True)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
