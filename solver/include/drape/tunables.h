// Compile-time tunables, each with the reason for its value.
#pragma once

namespace drape {

/// Largest cloth accepted (particles). 2^24: a 4095x4095 grid, ~100M constraints. The CPU
/// path holds about 140 bytes per constraint (model, plan, adjacency; measured 0.8-0.9 GB at
/// 1000x1000), so the largest grid needs ~14 GB: within a 24 GB host. Anything larger is
/// refused up front so a typo never tries to allocate terabytes.
constexpr long long kMaxParticles = 1LL << 24;

/// Memory a CPU simulation holds per constraint (bytes), for the message when a cloth does
/// not fit: model, plan, adjacency and solver copies, measured 0.8-0.9 GB at 1000x1000 (6M
/// constraints; 1.0 GB in jacobi mode). Only an estimate in a message; allocations themselves
/// decide.
constexpr long long kBytesPerConstraint = 140;

/// Shortest substep accepted (s). A resting particle starts to fall only if g dt^2 is more
/// than half the float32 spacing of its height (v = (x - p) / dt resets to 0 otherwise):
/// at dt = 1.6e-4 s that holds below y = 8 m. Measured: a cloth at 2.2 m never fell at
/// dt = 1.04e-4 s (160 substeps of 1/60 s) and fell at 1.11e-4 s (150).
constexpr float kMinSubstepDt = 1.6e-4f;

/// Most substeps per frame accepted.
constexpr int kMaxSubsteps = 10000;

/// Largest sphere centre coordinate, sphere radius and collision thickness accepted (m), and
/// likewise collider positions and sizes, copy offsets and fold gaps.
/// Float32 still spaces positions 0.06 mm apart at 1 km; a cloth inside a sphere of 1e20 m
/// was projected to its surface and turned NaN in the first frame.
constexpr float kMaxSceneExtent = 1000.0f;

/// Largest gravity component accepted (m/s^2): 100 g, twice what the viewer's control offers.
constexpr float kMaxGravity = 1000.0f;

/// Largest OBJ file read, per particle of the limit (kMaxParticles: 4 GiB). A vertex written
/// with full float precision, its normal and texture coordinate lines and its share of about
/// two triangles with v/vt/vn corners take ~210 bytes; a file larger than the limit allows
/// cannot become an accepted cloth, and the reader stops before reading it (or /dev/zero) whole.
constexpr long long kObjBytesPerParticle = 256;

/// Most frames one CLI run simulates (a typo must not run for days or store per-frame
/// timings in gigabytes).
constexpr int kMaxFrames = 1000000;

/// Grid cells accepted (m): from 0.1 mm (below it float32 positions at metre scale lose the
/// cell's digits) to 1 m (a cloth, not a building).
constexpr float kMinGridSpacing = 1e-4f;
/// Largest grid cell accepted (m), see kMinGridSpacing.
constexpr float kMaxGridSpacing = 1.0f;

/// Longest frame step a scene accepts (s): one frame per second is already a slide show, and a
/// typo of 60 for 1/60 must not become a minute-long step.
constexpr float kMaxFrameDt = 1.0f;

/// Most OpenMP threads a scene asks for: more than the largest host we run on has cores; a
/// typo must not start a million threads.
constexpr int kMaxThreads = 1024;

/// Constraints shorter than this (m) are skipped: their direction is undefined and
/// dividing by the length would give NaN.
constexpr float kMinConstraintLength = 1e-9f;

/// Hybrid mode: a color with at least this fraction of all constraints is solved as its
/// own independent pass; smaller colors join one Jacobi pass. Chosen by measurement
/// (docs/BENCHMARKS.md): on grids all 12 colors hold ~8% and stay colored; on irregular
/// meshes the long tail of tiny sets (each < 1%) costs a launch or a barrier apiece
/// while holding few constraints.
constexpr float kDefaultHybridFraction = 0.01f;

/// Iterated-greedy recoloring rounds tried after the first greedy coloring. Each round
/// re-runs first-fit with constraints grouped by their current color (largest index
/// first), which never increases the color count; a few rounds remove most of the tail.
constexpr int kRecolorRounds = 4;

/// Largest Jacobi relaxation omega accepted (SimParams::jacobi_scale). The linearised substep
/// is stable for every mesh iff omega <= 4/3 (constraint_math.h, above JacobiTerm); measured:
/// 1.33 drapes every stress mesh, 1.5 leaves slivers tangled, 1.7 diverges on three of them
/// (docs/BENCHMARKS.md). 1.3 keeps a margin for what the linearisation leaves out (contact,
/// large rotations).
constexpr float kMaxJacobiScale = 1.3f;

/// Gauss-Seidel (colored passes) is used only for constraints whose particles both have at
/// most this many constraints; the others join the mode's Jacobi pass. A high-valence hub
/// with light neighbours is moved once per color in a sweep, and that sweep's iteration has
/// slow complex eigenvalues, which the velocity update amplifies: needle fans of 28 spokes
/// (valence 56) and more blew up in coloring, hybrid and seed mode, 24 spokes did not
/// (docs/BENCHMARKS.md). Grids (12) and the Delaunay assets (<= 17) are below it, so their
/// plans are unchanged.
constexpr int kMaxGaussSeidelValence = 24;

/// Tiled mode: particles along a tile's side (a grid tile holds tile_size^2 particles; a mesh
/// tile is a cell of tile_size mean edges). Larger tiles leave fewer constraints to the
/// shifted tiling and the colored rest; smaller ones give a GPU more blocks and a CPU core
/// a tile that stays in L1. Chosen by measurement (docs/BENCHMARKS.md, "Tiled mode").
constexpr int kDefaultTileSize = 16;
/// Smallest tile side accepted: below 4 a bending constraint (two edges) crosses most tiles.
constexpr int kMinTileSize = 4;
/// Largest tile side accepted: 64^2 particles of 16 bytes are 64 KiB, a quarter of an SM's
/// shared memory on sm_90 (CUDA keeps a tile's positions there while it solves).
constexpr int kMaxTileSize = 64;
/// Tiled mode: a cell holding more particles than this (a dense patch of a mesh) is split in
/// four, and again, until each piece fits; see kMaxTileSize for the size.
constexpr int kMaxTileParticles = 4096;

/// omp: consecutive independent or Jacobi passes smaller than this (constraints) run on one
/// thread as one stretch between two barriers. A barrier costs about as much as solving a few
/// hundred constraints with spinning waits and tens of microseconds with sleeping ones, so a
/// tail of tiny passes (a fan's centre needs one color per constraint) paid a wake-up each
/// (docs/BENCHMARKS.md, "CPU kernels").
constexpr int kSerialPassMax = 1024;

/// CPU Jacobi passes: a block of 16 particles takes its rows 16 lanes at a time, one vector
/// step per entry of its longest row, unless that would do more than this many slots per real
/// entry (a hub next to short rows, the sparse rows of a hybrid pass): then its rows go one
/// particle at a time. A vector slot costs ~1.7 ns and an entry done alone ~9 ns (both
/// kernels, AVX-512), so padding pays up to ~5 slots per entry (docs/BENCHMARKS.md, "CPU
/// kernels").
constexpr int kJacobiBlockPadding = 4;

/// CPU Jacobi passes whose rows with entries are at most this share of the particles (1 in
/// kJacobiSparseShare) are done row by row over those rows alone, rather than in sweeps over
/// every block: hybrid's tail on a mesh touches 2-14 % of the particles scattered over most
/// blocks, whose sweeps cost about what the whole cloth's would; there the rows alone are
/// 2-4x cheaper (docs/BENCHMARKS.md, "CPU kernels", the sparse Jacobi pass). A quarter keeps
/// every measured tail on that path and whole-cloth passes (the jacobi mode) on the sweeps.
constexpr int kJacobiSparseShare = 4;

/// omp with automatic threads: frames between two probes of another thread count, first and
/// at most. A probe runs part of a frame at a count that is usually slower; the interval
/// doubles after each losing probe, so on a steady machine probes cost well under 1 % of the
/// time, and a change of load is noticed within the cap (about a second at 60 frames/s).
constexpr int kGovernorMinInterval = 4;
constexpr int kGovernorMaxInterval = 64;  ///< see kGovernorMinInterval
/// Substeps of a probe frame run at the probed count (the rest at the current one): enough
/// to time (5 of the default 30), few enough that a probe at a count that stalls on a busy
/// machine costs a fraction of a frame.
constexpr int kGovernorProbeSubsteps = 5;
/// A probe must beat the current count's recent median time per substep by this fraction
/// (twice in a row) to replace it: frame times on a shared machine scatter by a few percent.
constexpr double kGovernorMargin = 0.05;
/// The current count's recent median rising by this factor over its best means the machine
/// changed: probing restarts at the shortest interval.
constexpr double kGovernorSlowdown = 1.3;

/// The viewer's cost estimate for a preset before anything runs (its solves per frame at the
/// running cloth's measured rate, or, unmeasured, at these): constraint solves per second of
/// the CPU backends on the 2-core VM (118-260 M/s, docs/BENCHMARKS.md "Backends x modes x
/// sizes") and of cuda on an H100 (500x500 seed in 1.44 ms a frame: 31 G/s, "GPU"). Only an
/// estimate in a message: it decides whether the viewer asks first, never what runs.
constexpr double kCpuSolvesPerSecond = 1.5e8;
constexpr double kCudaSolvesPerSecond = 3.0e10;  ///< see kCpuSolvesPerSecond
/// Self-collision's share in that estimate: it costs 2.3-7.5x a CPU frame (docs/BENCHMARKS.md,
/// Self-collision).
constexpr double kSelfCollisionCostFactor = 4.0;

/// Default contact friction (SimParams::friction: each substep in contact, the particle's motion
/// along the surface is cut by this fraction). The lecture's 0.01 let every cloth smaller than
/// the 5 m default slide off the sphere within seconds (600 frames, serial: a 3 m cloth of 5 cm
/// cells ended at mean_y 0.01 m, 2 m and 4 m cloths likewise; 0.2 still lost the 2 and 3 m
/// cloths, 0.3 kept all). 0.4 keeps the 2, 3, 4 and 5 m cloths draped (mean_y 1.57, 1.23, 0.70,
/// 0.65 m at 1 mm thickness) with a margin over 0.3. The lecture's scene file keeps its 0.01.
constexpr float kDefaultFriction = 0.4f;

/// Default contact thickness (SimParams::thickness, m): the cloth rests this far above the
/// sphere, the ground and the colliders. The lecture's 1 mm: 5 mm (which would keep a 5 cm
/// cell's flat triangles, dipping 2.6 mm, outside the 0.5 m sphere) fed energy into a resting
/// cloth together with the default friction (the soak test's zipped_disc at rest: +18 % in 3 s
/// at 5 mm and 0.4, +0.0 % at 1 mm and 0.4, at 5 mm and 0.01). What the chord dips the
/// renderer hides instead (drawn_collider, app/render/renderer_impl.h).
constexpr float kDefaultThickness = 0.001f;

/// The mouse drag: compliance of the zero-length XPBD distance constraint between the held
/// particle and the target (m/N for a particle of inverse mass 1). At the default 1/1800 s
/// substep it moves a free particle 1/(1 + 1e-5 / dt^2) = 3 % of the way to the target per
/// substep before the cloth's constraints pull back: a stiff but finite spring, so a hard pull
/// stretches the cloth where it is held instead of teleporting one particle (the kinematic drag
/// did: max stretch 1.3 in hybrid and 3.3 in Jacobi after a 2 m flick on a 60x60 cloth of 5 cm
/// cells, and the cloth rose after release), and letting go removes only the spring. Measured
/// on that flick (tests/unit/test_drag.cpp): 1e-7 stretched 0.72 (hybrid) and 2.8 (Jacobi), 1e-6
/// 0.49 and 2.1, 1e-5 0.42 and 0.71, 1e-4 0.12 and 0.30 but then the 3 m cloth can no longer be
/// lifted by one particle (it rose 0.3 m less than the target).
constexpr float kDragCompliance = 1e-5f;

/// The mouse drag's speed (SimParams::drag_speed, m/s): the attachment pulls toward an anchor
/// that follows the mouse's point at most this fast (this times the substep per substep), so a
/// mouse jumped far is followed, not leapt to. Measured (bench/drag_study.cpp, docs/BENCHMARKS.md
/// "Drag speed"; 60x60 cloth of 5 cm cells at rest on the sphere, the target jumped 2 m up): the
/// held particle then moves at most 1.3 times this (13.6 m/s without the bound; 1.8 times held on
/// top of the sphere, below the 2 times a spring swings to when its end starts moving), let go a
/// sixth of a second in, the cloth's centre of mass rises after release 0.2 cm above where the
/// drag took it at 2 m/s, 1.5 cm at 3, 7.8 cm at 5 and 13.6 cm without the bound. 2 m/s still
/// lifts the 3 m cloth by a metre in half a second (a brisk hand); 1 m/s would take a second.
constexpr float kDragSpeed = 2.0f;
/// Largest drag speed accepted (m/s): a flick of the whole scene in a frame. Faster is a typo.
constexpr float kMaxDragSpeed = 1000.0f;

/// The drag's dashpot (SimParams::drag_damping, 1/s; common/dashpot_math.h): while a drag is
/// held, each substep the free particles take 1 - exp(-c dt) of the difference between the
/// cloth's mean velocity and the anchor's, only where that slows the cloth's centre of mass.
/// The spring alone lets a lifted cloth bounce on it (3721 kg on 1e5 N/m, 0.8 Hz, undamped): let
/// go mid-bounce it rose up to 0.55 m above where it was let go. Measured (bench/drag_study.cpp
/// lift, docs/BENCHMARKS.md "Damping the drag spring"; the 60x60 cloth lifted 4 m, let go 0-1 s
/// after the anchor stopped): the largest rise after release 0.111 m at 10 (0.024 let go
/// mid-bounce), 0.045 m at 20 (0.005 mid-bounce), 0.007 m at 40. 20: about twice critical for
/// that cloth (2 sqrt(k / M) = 10.4), a bounce gone within a few frames, and let go while the hand
/// still moves the cloth keeps only the drag's own speed (0.045 m of the 0.2 m that 2 m/s could
/// throw it). The rate is per unit mass: every cloth is braked alike.
constexpr float kDragDamping = 20.0f;
/// Largest drag damping accepted (1/s): at 1000 a substep of 1/1800 s takes 43 % of the
/// relative velocity; more is the cloth's centre of mass stopped dead at every overshoot.
constexpr float kMaxDragDamping = 1000.0f;

/// Tethers (SimParams::tethers, common/tethers.h): each tether's length is its particle's
/// geodesic rest distance to its pin times (1 + this). The stretch of the constraints at a pin
/// can reach this fraction at most (the pin's neighbours are tethered at their rest length), so
/// it is the bound, not a looseness to tune: 0 keeps them at their rest length, as
/// PhysX's default tether stretch limit of 1 does. A slack only lets the cloth stretch visibly
/// before the tether takes over; nothing measured here needed one.
constexpr float kTetherSlack = 0.0f;
/// Largest tear strain accepted (SimParams::tear_strain): a constraint at 10 times its rest
/// length is torn already by any measure; a larger value is a typo for "never".
constexpr float kMaxTearStrain = 10.0f;

/// Air (AirParams) defaults. Density of air at sea level and 20 C (kg/m^3).
constexpr float kAirDensity = 1.2f;
/// Drag coefficient of a flat plate face-on to the flow: about 1.2 for a square plate
/// (Hoerner, Fluid-Dynamic Drag, 1965); 1 keeps round numbers in the terminal-velocity test.
constexpr float kAirDragCoefficient = 1.0f;
/// Lift coefficient of the thin-plate model (peak lift at 45 degrees is half of it): cloth
/// flags are modelled with lift of the order of the drag (FleX's demos use lift about 0.6
/// of drag); 0.5 makes a flag wave without lifting it above its pole.
constexpr float kAirLiftCoefficient = 0.5f;
/// A cloth's mass per area (kg/m^2): cotton and flag nylon weigh 0.1-0.3; 0.2 gives a
/// falling sheet a terminal speed of 1.8 m/s in still air, as a sheet of paper roughly has.
constexpr float kClothDensity = 0.2f;
/// Gust time scale (s): gusts of a breeze rise and fall over a second or two.
constexpr float kGustPeriod = 1.5f;
/// Largest wind speed accepted (m/s): a hurricane is 70; past it the explicit air force
/// would move a light cloth by more than its cell in a substep.
constexpr float kMaxWindSpeed = 100.0f;

/// Ray picks ignore hits closer than this along the ray (m), e.g. the camera plane.
constexpr float kPickMinDistance = 1e-4f;

// --- Contacts: self-collision and colliders ---

/// Self-collision: neighbours kept per particle in its contact list. In a pile of four layers
/// at the default radius a particle has about 12-20 candidates within the query distance;
/// 32 leaves room for crumpled folds. A particle with more keeps the first 32 in the fixed
/// query order on every backend (so results stay bitwise equal) and the overflow is counted.
constexpr int kSelfMaxNeighbours = 32;

/// Self-collision: same-cell candidates examined per particle and list rebuild. Bounds the
/// work when a radius close to the cloth's size puts thousands of particles in one cell
/// (nearly all then excluded as rest neighbours), which would otherwise cost O(n^2).
constexpr int kSelfMaxCandidates = 1024;

/// Self-collision: the contact lists hold pairs within (1 + margin) contact distances and are
/// rebuilt once any particle has moved more than half the margin since the last build, so no
/// pair that comes into contact is missed. Chosen by measurement (docs/BENCHMARKS.md,
/// Self-collision): larger margins rebuild less often but give longer lists.
constexpr float kSelfMargin = 0.5f;

/// Fastest a collider pushes a particle out of a penetration it already had at the start of
/// a substep (m/s): a collider placed into a resting cloth lifts it at this speed instead of
/// throwing it (a full push out of 10 cm in one of 30 substeps at 60 Hz is 180 m/s). 0.2 m/s: a particle leaving a
/// penetration at this speed rises v^2 / 2g = 2 mm after it is out; a 10 cm box placed
/// under a cloth lifts it in half a second. Contacts made within a substep are resolved
/// fully, as before.
constexpr float kMaxDepenetrationSpeed = 0.2f;
/// Fastest a collider moved by hand goes (m/s; Simulation::move_collider, the viewer's collider
/// drag): the collider follows the pointer at most this fast and catches up once it stops.
/// What rests on it is carried by friction at the collider's speed, so this bounds what a
/// jerked mouse can give the cloth: after a stop the cloth slides on or rises at most
/// v^2 / 2g = 5 cm at 1 m/s, where an unbounded flick of 100 pixels in one frame (1 m at the
/// field's 1 cm a pixel) would move the collider at 60 m/s. 1 m/s is a brisk hand (a tray
/// carried across a room) and moves a collider across a 1 m cloth in a second.
constexpr float kMaxColliderDragSpeed = 1.0f;

/// Colliders: a contact whose outward normal turned by more than 60 degrees (cosine below
/// this) since the substep's start came in through another face than the nearest one now, and
/// is resolved along the normal it came in by (collide_particle, common/collider_math.h). A
/// box's neighbouring faces are 90 degrees apart and opposite faces of a thin wall 180; a
/// particle sliding over a box's edge or a curved surface turns its normal by a few degrees a
/// substep and keeps the nearest-face push.
constexpr float kMinFaceAgreement = 0.5f;

/// Self-collision on the CPU: the list rebuild indexes the cells through a dense grid over the
/// cells' bounding box (a row of three cells is one range: 9 lookups per cell instead of 27
/// hashed ones) when that grid has at most this many cells per particle (4 bytes each), else
/// through the hash. The 60x60 cloth falling onto the sphere needs at most 7.1 (8.8 with 5 cm
/// cells; docs/BENCHMARKS.md, Self-collision); a cloth spread far apart falls back to the hash.
/// Same lists either way.
constexpr int kSelfGridCellsPerParticle = 32;

/// Self-collision: pairs closer than this many contact distances in the model's rest
/// positions are never pushed apart (they are the cloth's own neighbours). Just above 1 so
/// grid neighbours at exactly one spacing (2 radii by default) are excluded despite rounding.
constexpr float kSelfRestExclusion = 1.01f;

/// Most colliders in one scene: every particle tests every collider each substep.
constexpr int kMaxColliders = 64;

/// Most colliders resolved before the solve (ColliderResolve::BeforeSolve), the scene's sphere
/// and ground included: they travel in the substep's constants (a kernel argument of every
/// launch on the GPU), so their number is fixed; 8 leaves six beyond the sphere and ground.
constexpr int kMaxIntegrateColliders = 8;

/// Most keys of one collider's keyframed motion: a pose is found by a walk along the keys each
/// substep, on the host; a scene file's animation needs tens, not thousands.
constexpr int kMaxMotionKeys = 1024;

/// Largest collider SDF accepted (bytes, host; the GPU holds a second copy). 256 MiB is a
/// 400^3 grid: 2.5 mm cells over a 1 m object. Finer grids are refused with their size.
constexpr long long kMaxSdfBytes = 256LL << 20;

/// Default SDF resolution: cells across the mesh's largest extent (1.04 cm on a 1 m table;
/// 2 MiB of SDF for the table asset).
constexpr int kSdfDefaultCells = 96;

/// Mesh colliders hold the cloth this many SDF cells farther out than the thickness. The
/// trilinear field cuts the corner at sharp convex edges: the cloth rested up to 0.24-0.26
/// cells inside the true table edge at 32 and 64 cells (docs/BENCHMARKS.md, Self-collision),
/// and flat faces are exact, so the allowance is the visible gap there.
constexpr float kSdfEdgeAllowance = 0.3f;

/// Far-field ratio of the fast winding number (Barill et al. 2018): a tree node whose centre
/// is more than this many of its radii away counts as one dipole. Their choice of 2 for the
/// first-order expansion; the inside test (w >= 0.5) sits where w is 0 or 1 away from holes,
/// and nearer than 2 radii every triangle is summed exactly.
constexpr double kWindingBeta = 2.0;

/// Thin open sheets (open pieces that enclose nothing) hold the cloth this many SDF cells
/// farther out than a closed surface: their field is the unsigned distance less this. The
/// trilinear field of an unsigned distance does not reach zero between two nodes on either side
/// of a sheet (it bottoms out at up to half a cell there, sheet midway between nodes), so with
/// a thin contact the cloth stepped through such a sheet: the reach (thickness +
/// kSdfEdgeAllowance cells) must pass the field's half-cell floor with room for a substep's
/// fall (tests/unit/test_collider_winding.cpp, a sheet midway between nodes).
constexpr float kSheetShellCells = 0.5f;

/// Most folds of a folded start (FoldSpec): each adds a layer and a half turn of cloth; past
/// a few dozen the panels are narrower than the turns on any cloth the viewer can show.
constexpr int kMaxFolds = 32;

/// Most copies of a cloth in one scene (CopySpec): a bound for bad input, not a cost limit
/// (the particle limit applies to the total as well).
constexpr int kMaxCopies = 64;

/// SDF grid padding around the mesh (cells): particles farther out than this see no contact,
/// so the cloth's thickness is effectively capped at this many cells.
constexpr int kSdfPadCells = 3;

}  // namespace drape
