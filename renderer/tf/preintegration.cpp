// Pre-integrated classification tables; see preintegration.h.
#include "renderer/tf/preintegration.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <thread>

namespace tfs {

namespace {

// Opacities of 1 would be infinite optical depth: capped so that exp() stays finite.
constexpr double kMaxOpacity = 1.0 - 1e-12;

// exp in single precision (twice as fast as double here; relative error ~1e-7, below what the
// float table keeps) for the transmittances, all of them in [0, 1].
inline double fastExp(double x) { return static_cast<double>(std::exp(static_cast<float>(x))); }

struct Cells {
  std::vector<double> sigma;  ///< optical depth of one reference step, per cell
  std::vector<double> rgb;    ///< the cell's colour: emission-weighted mean (associated) or mean
};

// Writes every entry (i, j), i != j, via out(i, j, r, g, b, a). Non-associated: the mean colour
// from prefix sums. Associated: each diagonal |j − i| = Δ is swept with C(i) = w_i + e_i·(C(i+1)
// − w_{i+Δ}·P) for segments running up (P the transmittance of the cells between the two ends),
// and its mirror for segments running down, so each entry costs O(1); the cells' e and w for a
// given Δ serve both directions.
//
// Only the diagonals Δ = firstDelta, firstDelta + deltaStride, ... (the threads take turns).
template <typename Out>
void integrate(const Cells& cells, double length, bool associated, int firstDelta, int deltaStride,
               Out out) {
  const int cellsN = static_cast<int>(cells.sigma.size());
  const int n = cellsN + 1;
  std::vector<double> prefix(static_cast<std::size_t>(n), 0.0);  // Σ σ of the cells below k
  std::vector<double> colourPrefix(static_cast<std::size_t>(n) * 3, 0.0);
  for (int k = 0; k < cellsN; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    prefix[ku + 1] = prefix[ku] + cells.sigma[ku];
    for (std::size_t c = 0; c < 3; ++c) {
      colourPrefix[(ku + 1) * 3 + c] = colourPrefix[ku * 3 + c] + cells.rgb[ku * 3 + c];
    }
  }
  if (!associated) {
    for (int delta = firstDelta; delta < n; delta += deltaStride) {
      const double l = length / delta;
      for (int i = 0; i + delta < n; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        const std::size_t ju = iu + static_cast<std::size_t>(delta);
        const double a = 1.0 - std::exp(-l * (prefix[ju] - prefix[iu]));
        const double r = (colourPrefix[ju * 3] - colourPrefix[iu * 3]) / delta;
        const double g = (colourPrefix[ju * 3 + 1] - colourPrefix[iu * 3 + 1]) / delta;
        const double b = (colourPrefix[ju * 3 + 2] - colourPrefix[iu * 3 + 2]) / delta;
        out(i, i + delta, r, g, b, a);
        out(i + delta, i, r, g, b, a);
      }
    }
    return;
  }
  std::vector<double> e(static_cast<std::size_t>(cellsN));
  std::vector<double> w(static_cast<std::size_t>(cellsN) * 3);
  for (int delta = firstDelta; delta < n; delta += deltaStride) {
    const double l = length / delta;
    for (int k = 0; k < cellsN; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      e[ku] = fastExp(-cells.sigma[ku] * l);
      for (std::size_t c = 0; c < 3; ++c) {
        w[ku * 3 + c] = cells.rgb[ku * 3 + c] * (1.0 - e[ku]);
      }
    }
    // Up (front i below back i + Δ, cells i .. i+Δ−1 in order): the top entry directly, then
    // downward.
    const int top = n - 1 - delta;
    std::array<double, 3> col{0.0, 0.0, 0.0};
    double trans = 1.0;
    for (int k = top; k < top + delta; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      for (std::size_t c = 0; c < 3; ++c) {
        col[c] += trans * w[ku * 3 + c];
      }
      trans *= e[ku];
    }
    out(top, top + delta, col[0], col[1], col[2], 1.0 - trans);
    for (int i = top - 1; i >= 0; --i) {
      const auto iu = static_cast<std::size_t>(i);
      const std::size_t last = iu + static_cast<std::size_t>(delta);
      const double p = fastExp(-l * (prefix[last] - prefix[iu + 1]));
      for (std::size_t c = 0; c < 3; ++c) {
        col[c] = w[iu * 3 + c] + e[iu] * std::max(0.0, col[c] - w[last * 3 + c] * p);
      }
      // A segment through cells of zero opacity emits exactly nothing (the recurrence would leave
      // a rounding residue): empty-space skipping relies on it.
      if (prefix[last] == prefix[iu]) {
        col = {0.0, 0.0, 0.0};
      }
      out(i, i + delta, col[0], col[1], col[2], 1.0 - e[iu] * p);
    }
    // Down (front i above back i − Δ, cells i−1 .. i−Δ in order): the bottom entry directly,
    // then upward.
    col = {0.0, 0.0, 0.0};
    trans = 1.0;
    for (int k = delta - 1; k >= 0; --k) {
      const auto ku = static_cast<std::size_t>(k);
      for (std::size_t c = 0; c < 3; ++c) {
        col[c] += trans * w[ku * 3 + c];
      }
      trans *= e[ku];
    }
    out(delta, 0, col[0], col[1], col[2], 1.0 - trans);
    for (int i = delta + 1; i < n; ++i) {
      const auto first = static_cast<std::size_t>(i - 1);         // the cell the segment starts in
      const auto last = static_cast<std::size_t>(i - 1 - delta);  // the cell the previous ended in
      const double p = fastExp(-l * (prefix[first] - prefix[last + 1]));
      for (std::size_t c = 0; c < 3; ++c) {
        col[c] = w[first * 3 + c] + e[first] * std::max(0.0, col[c] - w[last * 3 + c] * p);
      }
      if (prefix[first + 1] == prefix[static_cast<std::size_t>(i - delta)]) {
        col = {0.0, 0.0, 0.0};  // as above
      }
      out(i, i - delta, col[0], col[1], col[2], 1.0 - e[first] * p);
    }
  }
}

double opticalDepth(float alpha) {
  return -std::log1p(-std::clamp(static_cast<double>(alpha), 0.0, kMaxOpacity));
}

}  // namespace

PreIntegratedTable preIntegrate(const BakedTable& raw, double segmentInReferenceSteps,
                                bool associated) {
  const int n = raw.size;
  PreIntegratedTable t;
  t.size = n;
  t.lo = raw.lo;
  t.hi = raw.hi;
  t.rgba.assign(static_cast<std::size_t>(n) * n * 4, 0.0f);
  if (n < 2) {
    return t;
  }
  const double length = segmentInReferenceSteps;
  std::vector<double> sigma(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    sigma[static_cast<std::size_t>(i)] =
        opticalDepth(raw.rgba[static_cast<std::size_t>(i) * 4 + 3]);
  }
  // The cells between entries k and k + 1.
  Cells cells;
  cells.sigma.resize(static_cast<std::size_t>(n - 1));
  cells.rgb.resize(static_cast<std::size_t>(n - 1) * 3);
  for (int k = 0; k + 1 < n; ++k) {
    const auto a = static_cast<std::size_t>(k);
    const auto b = a + 1;
    const double s = sigma[a] + sigma[b];
    cells.sigma[a] = 0.5 * s;
    for (std::size_t c = 0; c < 3; ++c) {
      const double ca = raw.rgba[a * 4 + c];
      const double cb = raw.rgba[b * 4 + c];
      // Associated: the colour the cell emits, Ĉ weighted by σ; else the plain mean.
      cells.rgb[a * 3 + c] =
          associated && s > 0.0 ? (ca * sigma[a] + cb * sigma[b]) / s : 0.5 * (ca + cb);
    }
  }
  auto store = [&t, n](int front, int back, double r, double g, double b, double a) {
    float* p = &t.rgba[(static_cast<std::size_t>(back) * n + front) * 4];
    p[0] = static_cast<float>(r);
    p[1] = static_cast<float>(g);
    p[2] = static_cast<float>(b);
    p[3] = static_cast<float>(a);
  };
  // Two threads, taking the diagonals in turn (each writes only its own entries): about half the
  // time of one on two cores (tfs_bench BM_PreIntegrate1024).
  std::thread helper([&] { integrate(cells, length, associated, 2, 2, store); });
  integrate(cells, length, associated, 1, 2, store);
  helper.join();
  for (int i = 0; i < n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const double a = 1.0 - std::exp(-sigma[iu] * length);
    const double k = associated ? a : 1.0;
    store(i, i, raw.rgba[iu * 4] * k, raw.rgba[iu * 4 + 1] * k, raw.rgba[iu * 4 + 2] * k, a);
  }
  return t;
}

std::array<double, 4> lookupPreIntegrated(const PreIntegratedTable& table, double front,
                                          double back) {
  const int n = table.size;
  std::array<double, 4> out{0.0, 0.0, 0.0, 0.0};
  if (n < 1) {
    return out;
  }
  const double scale = (n - 1) / (table.hi - table.lo);
  const double u = std::clamp((front - table.lo) * scale, 0.0, n - 1.0);
  const double v = std::clamp((back - table.lo) * scale, 0.0, n - 1.0);
  const int i0 = std::min(static_cast<int>(u), n - 1);
  const int j0 = std::min(static_cast<int>(v), n - 1);
  const int i1 = std::min(i0 + 1, n - 1);
  const int j1 = std::min(j0 + 1, n - 1);
  const double fu = u - i0;
  const double fv = v - j0;
  auto at = [&](int i, int j, std::size_t c) {
    return static_cast<double>(table.rgba[(static_cast<std::size_t>(j) * n + i) * 4 + c]);
  };
  for (std::size_t c = 0; c < 4; ++c) {
    const double lo = at(i0, j0, c) * (1.0 - fu) + at(i1, j0, c) * fu;
    const double hi = at(i0, j1, c) * (1.0 - fu) + at(i1, j1, c) * fu;
    out[c] = lo * (1.0 - fv) + hi * fv;
  }
  return out;
}

}  // namespace tfs
