#pragma once
// The domain the tool answers for, in one place: every option, data file and library entry point checks
// against these, so that a value accepted by one command is accepted by all.
namespace helicoseir {

// alpha = omega^2 l / g. Above 1e4 the highest modes turn by more than the shooting and the default meshes
// resolve to their stated accuracy.
inline constexpr double kMaxAlpha = 1e4;
// The modes born below kMaxAlpha (alpha_63 = 9716, alpha_64 = 10028 > kMaxAlpha; tested in tests/linear).
inline constexpr int kMaxMode = 63;
// ANCF elements of one chain: the banded matrices of 1e5 elements take about 60 MB.
inline constexpr int kMaxElements = 100000;
// Points of a sampled shape, of a sweep's branch.
inline constexpr int kMaxSamples = 100000;

}  // namespace helicoseir
