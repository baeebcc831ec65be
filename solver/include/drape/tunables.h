// Compile-time tunables, each with the reason for its value.
#pragma once

namespace drape {

/// Largest cloth accepted (particles). 2^24: a 4096x4096 grid; about 100M constraints
/// (1.6 GB) is what a 24 GB host and an 80 GB GPU still hold comfortably. Anything larger
/// is refused up front so a typo never tries to allocate terabytes.
constexpr long long kMaxParticles = 1LL << 24;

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

/// Jacobi: a particle with more corrections than this in one pass moves by
/// s * kJacobiFullValence / count times their sum instead of s times it. The seed's global s
/// (0.2-0.25) is tuned for a grid, where a particle has at most 12 constraints; a sum of many
/// more overshoots (a fan vertex with 96 diverged to NaN in 14 frames). Up to 12 the scale is
/// exactly s, so grids give bitwise the seed's update.
constexpr int kJacobiFullValence = 12;

/// Ray picks ignore hits closer than this along the ray (m), e.g. the camera plane.
constexpr float kPickMinDistance = 1e-4f;

}  // namespace drape
