// Pre-integrated classification (Engel, Kraus & Ertl 2001; Real-Time Volume Graphics §4.5): a 2D
// table that holds, for a ray segment whose value runs linearly from s_f (front, toward the eye)
// to s_b (back) over one step, the segment's opacity and colour integrated through the TF, so that
// thin features of a steep TF between two samples are not missed.
//
// Built from a baked 1D table of n entries (RGB = Ĉ, A = α at the reference step, no correction,
// not associated) in O(n²), incrementally along each diagonal of the table (after Lum, Wilson & Ma
// 2004): the TF is taken as constant on each cell between two entries (the mean of its ends), so a
// segment crossing Δ cells is Δ sub-segments of length L/Δ, composited front to back exactly.
//   opacity  A = 1 − exp(−(L/Δ)·Σ σ_k),  σ = −ln(1 − α) (optical depth of one reference step)
//   colour   C = Σ_k Ĉ_k·(1 − e^(−σ_k·L/Δ))·Π_{m before k} e^(−σ_m·L/Δ)      (associated)
//            C = mean of Ĉ over the segment                                   (non-associated)
// L is the step in reference steps with opacity correction (Δt̃/Δt_ref), and 1 without it (then a
// homogeneous segment has opacity α at any step, as docs/contract.md's "off" says). A segment whose
// values stay in one entry (s_f = s_b) gets A = 1 − (1 − α)^L and C = Ĉ·A: the homogeneous slab
// stays exact.
#pragma once

#include <array>
#include <vector>

#include "renderer/tf/transfer_function.h"

namespace tfs {

struct PreIntegratedTable {
  int size = 0;  ///< n: entries per axis, over data values [lo, hi] as the 1D table's
  double lo = 0.0;
  double hi = 1.0;
  /// n × n RGBA; entry (front i, back j) at index (j·n + i)·4: x is the front value, y the back.
  std::vector<float> rgba;
};

/// The table for segments of `segmentInReferenceSteps` reference steps (L above), from `raw`
/// (baked with opacity correction off and association off). `associated` as in docs/contract.md §1.
PreIntegratedTable preIntegrate(const BakedTable& raw, double segmentInReferenceSteps,
                                bool associated);

/// The table's bilinear lookup at data values (front, back), as the shader's texture() does with
/// linear filtering and clamp to edge: RGBA.
std::array<double, 4> lookupPreIntegrated(const PreIntegratedTable& table, double front,
                                          double back);

/// The entries per axis the renderer uses (tfs_bench BM_PreIntegrate1024 times a rebuild),
/// 16 MiB as RGBA32F.
inline constexpr int kPreIntegratedEntries = 1024;

}  // namespace tfs
