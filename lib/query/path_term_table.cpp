#include "query/path_term_table.h"

#include "core/units.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace plenoscene {
namespace {

constexpr int kFinePerInterval = 8;
constexpr int kMaxNodes = 33;  // per axis
constexpr std::size_t kCheckPaths = 24;
constexpr double kSmallestTau = 1e-300;

struct Ranges {
  std::array<double, 4> lo, hi;  // a, b, ln t; [3] unused (the heights below)
  double surfaceZ0 = std::numeric_limits<double>::max(), surfaceZ1 = std::numeric_limits<double>::lowest();
  double sensorZ0 = std::numeric_limits<double>::max(), sensorZ1 = std::numeric_limits<double>::lowest();
  // Horizontal extents of the surface points ([0]) and of the sensors ([1]).
  std::array<double, 2> x0{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  std::array<double, 2> x1{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  std::array<double, 2> y0 = x0, y1 = x1;
  std::size_t paths = 0;
  void extend(int end, const Vec3d& p) {
    x0[end] = std::min(x0[end], p.x), x1[end] = std::max(x1[end], p.x);
    y0[end] = std::min(y0[end], p.y), y1[end] = std::max(y1[end], p.y);
  }
  Ranges() {
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
  }
  void join(const Ranges& o) {
    for (int k = 0; k < 4; ++k) lo[k] = std::min(lo[k], o.lo[k]), hi[k] = std::max(hi[k], o.hi[k]);
    for (int e = 0; e < 2; ++e) {
      x0[e] = std::min(x0[e], o.x0[e]), x1[e] = std::max(x1[e], o.x1[e]);
      y0[e] = std::min(y0[e], o.y0[e]), y1[e] = std::max(y1[e], o.y1[e]);
    }
    surfaceZ0 = std::min(surfaceZ0, o.surfaceZ0), surfaceZ1 = std::max(surfaceZ1, o.surfaceZ1);
    sensorZ0 = std::min(sensorZ0, o.sensorZ0), sensorZ1 = std::max(sensorZ1, o.sensorZ1);
    paths += o.paths;
  }
};

// Barycentric weights of the Chebyshev–Lobatto interpolant on n nodes (Berrut & Trefethen
// 2004, eq. 5.4) at s ∈ [−1, 1]; nodes s_j = cos(π j/(n − 1)), with x = mid + half·s.
void chebyshevWeights(int n, double s, double* w) {
  if (n == 1) {
    w[0] = 1;
    return;
  }
  double total = 0;
  for (int j = 0; j < n; ++j) {
    const double node = std::cos(kPi * j / (n - 1));
    if (std::abs(s - node) < 1e-14) {
      std::fill_n(w, n, 0.0);
      w[j] = 1;
      return;
    }
    const double sign = (j % 2 ? -1.0 : 1.0) * (j == 0 || j == n - 1 ? 0.5 : 1.0);
    w[j] = sign / (s - node);
    total += w[j];
  }
  for (int j = 0; j < n; ++j) w[j] /= total;
}

// Applies `matrix` (rows m × columns n) along one axis of a row-major array whose
// dimensions are `dims` (the axis of length n becomes m).
std::vector<double> alongAxis(const std::vector<double>& in, std::vector<std::size_t>& dims, std::size_t axis,
                              const std::vector<std::vector<double>>& matrix) {
  std::size_t outer = 1, inner = 1;
  for (std::size_t k = 0; k < axis; ++k) outer *= dims[k];
  for (std::size_t k = axis + 1; k < dims.size(); ++k) inner *= dims[k];
  const std::size_t n = dims[axis], m = matrix.size();
  std::vector<double> out(outer * m * inner, 0.0);
  for (std::size_t o = 0; o < outer; ++o) {
    for (std::size_t i = 0; i < m; ++i) {
      double* target = &out[(o * m + i) * inner];
      for (std::size_t j = 0; j < n; ++j) {
        const double w = matrix[i][j];
        if (w == 0) continue;
        const double* source = &in[(o * n + j) * inner];
        for (std::size_t r = 0; r < inner; ++r) target[r] += w * source[r];
      }
    }
  }
  dims[axis] = m;
  return out;
}

}  // namespace

PathTermTable::PathTermTable(const Atmosphere& atmosphere, const Vec3d& localToWorld_m, std::size_t count,
                             const std::function<PathGeometry(std::size_t)>& pathOf, std::vector<std::size_t> channels,
                             double tolerance, std::size_t callBudget)
    : localToWorld_m_(localToWorld_m), channels_(std::move(channels)) {
  const auto start = std::chrono::steady_clock::now();
  quality_.tolerance = tolerance;
  // The mean direction is the projection's centre (its pole is the opposite direction).
  const Vec3d mean = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, count, 4096), Vec3d(0, 0, 0),
      [&](const tbb::blocked_range<std::size_t>& r, Vec3d sum) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const PathGeometry p = pathOf(i);
          const Vec3d d = p.sensor_m - p.surface_m;
          const double t = d.length();
          if (t > 0) sum += d / t;
        }
        return sum;
      },
      [](const Vec3d& a, const Vec3d& b) { return a + b; });
  centre_ = mean.length() > 1e-3 * static_cast<double>(count) ? mean.normalized() : Vec3d(0, 0, 1);
  const Vec3d helper = std::abs(centre_.z) < 0.9 ? Vec3d(0, 0, 1) : Vec3d(1, 0, 0);
  across1_ = (helper % centre_).normalized();
  across2_ = centre_ % across1_;
  const Ranges ranges = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, count, 4096), Ranges(),
      [&](const tbb::blocked_range<std::size_t>& r, Ranges acc) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const PathGeometry p = pathOf(i);
          double t = 0;
          const std::array<double, 4> c = coordinates(p, t);
          if (!(t > 0)) continue;
          for (int k = 0; k < 4; ++k) acc.lo[k] = std::min(acc.lo[k], c[k]), acc.hi[k] = std::max(acc.hi[k], c[k]);
          acc.extend(0, p.surface_m);
          acc.extend(1, p.sensor_m);
          acc.surfaceZ0 = std::min(acc.surfaceZ0, p.surface_m.z),
          acc.surfaceZ1 = std::max(acc.surfaceZ1, p.surface_m.z);
          acc.sensorZ0 = std::min(acc.sensorZ0, p.sensor_m.z), acc.sensorZ1 = std::max(acc.sensorZ1, p.sensor_m.z);
          ++acc.paths;
        }
        return acc;
      },
      [](Ranges a, const Ranges& b) {
        a.join(b);
        return a;
      });
  if (ranges.paths == 0) {  // every path has zero length: nothing to tabulate
    quality_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return;
  }
  // The height axis: the sensor's when it varies less than the surface's (one value for a
  // pinhole), else the surface point's. The same end of the path is placed at the centre of
  // its horizontal extent: on a spherical Earth the other end, up to hundreds of km away for
  // a slant view from orbit, then keeps its true altitude.
  sensorHeight_ = ranges.sensorZ1 - ranges.sensorZ0 <= ranges.surfaceZ1 - ranges.surfaceZ0;
  const int anchor = sensorHeight_ ? 1 : 0;
  centreX_m_ = 0.5 * (ranges.x0[anchor] + ranges.x1[anchor]);
  centreY_m_ = 0.5 * (ranges.y0[anchor] + ranges.y1[anchor]);
  std::array<double, 4> lo = ranges.lo, hi = ranges.hi;
  lo[3] = sensorHeight_ ? ranges.sensorZ0 : ranges.surfaceZ0;
  hi[3] = sensorHeight_ ? ranges.sensorZ1 : ranges.surfaceZ1;
  const std::array<double, 4> scale{1.0, 1.0, 1.0, 1.0 + std::abs(hi[3])};
  for (int k = 0; k < 4; ++k) {
    axes_[k].lo = lo[k];
    axes_[k].hi = hi[k];
    axes_[k].nodes = hi[k] - lo[k] > 1e-9 * scale[k] ? 2 : 1;
  }
  // Check paths: evenly spread over the query's paths of non-zero length.
  std::vector<PathGeometry> checks;
  std::vector<std::size_t> candidates;
  const std::size_t stride = std::max<std::size_t>(1, count / (kCheckPaths * 4));
  for (std::size_t i = stride / 2; i < count; i += stride) {
    const PathGeometry p = pathOf(i);
    if ((p.sensor_m - p.surface_m).length() > 0) candidates.push_back(i);
  }
  for (std::size_t k = 0; k < kCheckPaths && !candidates.empty(); ++k) {
    checks.push_back(pathOf(candidates[(k * candidates.size()) / kCheckPaths]));
  }
  // The direct calls on the check paths and the resolution of each axis (a quarter of the
  // tolerance each: the four axes' errors add up) run side by side: each is a handful of
  // calls, too few to keep both cores busy alone.
  const std::size_t C = channels_.size();
  std::vector<double> directTau(checks.size() * C), directL(checks.size() * C);
  std::array<int, 4> resolved{};
  std::array<std::size_t, 4> resolveCalls{};
  tbb::task_group work;
  for (int k = 0; k < 4; ++k) {
    work.run([&, k] { resolved[k] = resolveAxis(atmosphere, k, tolerance / 4, resolveCalls[k]); });
  }
  tbb::parallel_for(std::size_t{0}, checks.size(), [&](std::size_t i) {
    const PathTerms terms =
        atmosphere.path(checks[i].surface_m + localToWorld_m_, checks[i].sensor_m + localToWorld_m_);
    for (std::size_t c = 0; c < C; ++c) {
      directTau[i * C + c] = terms.transmittance[channels_[c]];
      directL[i * C + c] = terms.radiance[channels_[c]];
    }
  });
  work.wait();
  for (int k = 0; k < 4; ++k) {
    axes_[k].nodes = resolved[k];
    quality_.atmosphereCalls += resolveCalls[k];
  }
  const auto tensorCalls = [&] {
    std::size_t calls = 1;
    for (const Axis& a : axes_) calls *= static_cast<std::size_t>(a.nodes);
    return calls;
  };
  while (quality_.atmosphereCalls + tensorCalls() > callBudget) {  // over budget: coarsen the finest axis
    int finest = 0;
    for (int k = 1; k < 4; ++k) finest = axes_[k].nodes > axes_[finest].nodes ? k : finest;
    if (axes_[finest].nodes <= 2) break;
    axes_[finest].nodes = (axes_[finest].nodes + 1) / 2;
  }

  quality_.checkedPaths = checks.size();
  quality_.atmosphereCalls += checks.size();

  std::vector<double> tau(C), L(C);
  for (;;) {
    build(atmosphere);
    double tauError = 0, pathError = 0;
    for (std::size_t i = 0; i < checks.size(); ++i) {
      at(checks[i], tau.data(), L.data());
      for (std::size_t c = 0; c < C; ++c) {
        const double t0 = directTau[i * C + c], l0 = directL[i * C + c];
        tauError = std::max(tauError, std::abs(tau[c] - t0) / std::max(t0, kSmallestTau));
        pathError = std::max(pathError, l0 > 0 ? std::abs(L[c] - l0) / l0 : std::abs(L[c]));
      }
    }
    quality_.largestTauError = tauError;
    quality_.largestPathRadianceError = pathError;
    std::array<int, 4> next{};
    std::size_t calls = 1;
    for (int k = 0; k < 4; ++k) {
      const int n = axes_[k].nodes;
      next[k] = n == 1 ? 1 : std::min(kMaxNodes, 2 * n - 1);
      calls *= static_cast<std::size_t>(next[k]);
    }
    bool refines = false;
    for (int k = 0; k < 4; ++k) refines = refines || next[k] != axes_[k].nodes;
    if (std::max(tauError, pathError) <= tolerance || !refines || quality_.atmosphereCalls + calls > callBudget) break;
    for (int k = 0; k < 4; ++k) axes_[k].nodes = next[k];
  }
  for (int k = 0; k < 4; ++k) quality_.nodes[k] = axes_[k].nodes;
  quality_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// (a, b): stereographic projection of u from the pole −centre_; then ln t and a height.
std::array<double, 4> PathTermTable::coordinates(const PathGeometry& p, double& length) const {
  const Vec3d d = p.sensor_m - p.surface_m;
  length = d.length();
  const double z = sensorHeight_ ? p.sensor_m.z : p.surface_m.z;
  if (!(length > 0)) return {0, 0, 0, z};
  const Vec3d u = d / length;
  const double denominator = 1 + (u ^ centre_);
  const double k = denominator > 1e-12 ? 1 / denominator : 1e12;
  return {(u ^ across1_) * k, (u ^ across2_) * k, std::log(length), z};
}

double PathTermTable::nodeOf(const Axis& axis, int j) const {
  if (axis.nodes == 1) return 0.5 * (axis.lo + axis.hi);
  const double s = std::cos(kPi * j / (axis.nodes - 1));
  return 0.5 * (axis.lo + axis.hi) + 0.5 * (axis.hi - axis.lo) * s;
}

// The tabulated quantities at one point of the coordinates: −ln τu / t and L_path / t.
void PathTermTable::valuesAt(const Atmosphere& atmosphere, const std::array<double, 4>& x, double* q) const {
  const std::size_t C = channels_.size();
  const double a = x[0], b = x[1], t = std::exp(x[2]), r2 = a * a + b * b;
  const Vec3d u = (across1_ * (2 * a) + across2_ * (2 * b) + centre_ * (1 - r2)) / (1 + r2);
  const Vec3d at(centreX_m_, centreY_m_, x[3]);
  const Vec3d surface = sensorHeight_ ? at - u * t : at;
  const PathTerms terms = atmosphere.path(surface + localToWorld_m_, surface + u * t + localToWorld_m_);
  for (std::size_t c = 0; c < C; ++c) {
    q[c] = -std::log(std::max(terms.transmittance[channels_[c]], kSmallestTau)) / t;
    q[C + c] = terms.radiance[channels_[c]] / t;
  }
}

// Nodes along one axis: the Lobatto interpolant on n nodes is compared, on three lines
// through the box (the other coordinates at their middle, lowest and highest), with the
// values at the n − 1 nodes that 2n − 1 nodes add (Lobatto sets nest, so each level only
// computes those); n doubles until the relative error of τu and L_path there is below
// `tolerance` on every line.
int PathTermTable::resolveAxis(const Atmosphere& atmosphere, int k, double tolerance, std::size_t& calls) const {
  const Axis axis = axes_[k];
  if (axis.nodes == 1) return 1;
  const std::size_t C = channels_.size(), Q = 2 * C;
  constexpr int kLines = 3;
  std::array<std::array<double, 4>, kLines> lines{};
  for (int line = 0; line < kLines; ++line) {
    for (int o = 0; o < 4; ++o) {
      const Axis& other = axes_[o];
      lines[line][o] = line == 0 ? 0.5 * (other.lo + other.hi) : (line == 1 ? other.lo : other.hi);
    }
  }
  const auto position = [&](int count, int j) {
    Axis a = axis;
    a.nodes = count;
    return nodeOf(a, j);
  };
  // values[line][j · Q + q] at the n current nodes.
  int n = 2;
  std::vector<std::vector<double>> values(kLines, std::vector<double>(2 * Q));
  tbb::parallel_for(0, kLines * 2, [&](int task) {
    std::array<double, 4> x = lines[task / 2];
    x[k] = position(2, task % 2);
    valuesAt(atmosphere, x, &values[task / 2][static_cast<std::size_t>(task % 2) * Q]);
  });
  calls += kLines * 2;
  while (2 * n - 1 <= kMaxNodes) {
    const int m = 2 * n - 1;
    std::vector<std::vector<double>> added(kLines, std::vector<double>(static_cast<std::size_t>(n - 1) * Q));
    tbb::parallel_for(0, kLines * (n - 1), [&](int task) {
      const int line = task / (n - 1), j = 2 * (task % (n - 1)) + 1;  // the odd nodes of the finer set
      std::array<double, 4> x = lines[line];
      x[k] = position(m, j);
      valuesAt(atmosphere, x, &added[line][static_cast<std::size_t>(task % (n - 1)) * Q]);
    });
    calls += static_cast<std::size_t>(kLines * (n - 1));
    double error = 0;
    for (int line = 0; line < kLines; ++line) {
      for (int i = 0; i + 1 < m; i += 2) {
        const int j = i + 1;
        double w[kMaxNodes];
        chebyshevWeights(n, std::cos(kPi * j / (m - 1)), w);
        const double t = std::exp(k == 2 ? position(m, j) : lines[line][2]);
        for (std::size_t q = 0; q < Q; ++q) {
          double interpolated = 0;
          for (int a = 0; a < n; ++a) interpolated += w[a] * values[line][static_cast<std::size_t>(a) * Q + q];
          const double truth = added[line][static_cast<std::size_t>(i / 2) * Q + q];
          error = std::max(error, q < C ? std::abs(std::expm1(-(interpolated - truth) * t))
                                        : (truth > 0 ? std::abs(interpolated / truth - 1) : 0.0));
        }
      }
    }
    if (error <= tolerance) break;
    for (int line = 0; line < kLines; ++line) {  // interleave: node j of m is node j/2 of n for even j
      std::vector<double> merged(static_cast<std::size_t>(m) * Q);
      for (int j = 0; j < m; ++j) {
        const double* source = j % 2 ? &added[line][static_cast<std::size_t>(j / 2) * Q]
                                     : &values[line][static_cast<std::size_t>(j / 2) * Q];
        std::copy(source, source + Q, &merged[static_cast<std::size_t>(j) * Q]);
      }
      values[line] = std::move(merged);
    }
    n = m;
  }
  return n;
}

void PathTermTable::build(const Atmosphere& atmosphere) {
  const std::size_t C = channels_.size(), Q = 2 * C;
  std::vector<std::size_t> dims;
  std::size_t nodes = 1;
  for (const Axis& a : axes_) {
    dims.push_back(static_cast<std::size_t>(a.nodes));
    nodes *= static_cast<std::size_t>(a.nodes);
  }
  dims.push_back(Q);
  std::vector<double> coarse(nodes * Q);
  tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t n) {
    std::array<int, 4> j{};
    std::size_t rest = n;
    for (int k = 3; k >= 0; --k) {
      j[k] = static_cast<int>(rest % static_cast<std::size_t>(axes_[k].nodes));
      rest /= static_cast<std::size_t>(axes_[k].nodes);
    }
    valuesAt(atmosphere,
             {nodeOf(axes_[0], j[0]), nodeOf(axes_[1], j[1]), nodeOf(axes_[2], j[2]), nodeOf(axes_[3], j[3])},
             &coarse[n * Q]);
  });
  quality_.atmosphereCalls += nodes;
  // The Chebyshev interpolant on a grid 8 times finer in the direction (a, b).
  fine_ = std::move(coarse);
  for (std::size_t k = 0; k < 4; ++k) {
    Axis& axis = axes_[k];
    axis.fine = axis.nodes == 1 ? 1 : kFinePerInterval * (axis.nodes - 1) + 1;
    if (k >= 2) {  // ln t and z keep their nodes: at() interpolates them exactly
      axis.fine = axis.nodes;
      continue;
    }
    std::vector<std::vector<double>> matrix(static_cast<std::size_t>(axis.fine), std::vector<double>(axis.nodes));
    for (int i = 0; i < axis.fine; ++i) {
      chebyshevWeights(axis.nodes, axis.fine == 1 ? 0.0 : -1.0 + 2.0 * i / (axis.fine - 1), matrix[i].data());
    }
    fine_ = alongAxis(fine_, dims, k, matrix);
  }
}

void PathTermTable::at(const PathGeometry& path, double* tau, double* L) const {
  const std::size_t C = channels_.size(), Q = 2 * C;
  double length = 0;
  const std::array<double, 4> x = coordinates(path, length);
  if (!(length > 0) || fine_.empty()) {
    std::fill_n(tau, C, 1.0);
    std::fill_n(L, C, 0.0);
    return;
  }
  std::array<std::size_t, 4> stride{};
  std::size_t s = Q;
  for (int k = 3; k >= 0; --k) {
    stride[k] = s;
    s *= static_cast<std::size_t>(axes_[k].fine);
  }
  // Direction: bilinear on the fine grid.
  std::array<std::size_t, 2> i0{};
  std::array<double, 2> f{};
  for (int k = 0; k < 2; ++k) {
    const Axis& a = axes_[k];
    if (a.fine == 1) continue;
    const double u = std::clamp((x[k] - a.lo) / (a.hi - a.lo), 0.0, 1.0) * (a.fine - 1);
    i0[k] = std::min(static_cast<std::size_t>(u), static_cast<std::size_t>(a.fine - 2));
    f[k] = u - static_cast<double>(i0[k]);
  }
  // Length and height: the Chebyshev interpolant itself (clamped to the tabulated range).
  double wT[kMaxNodes], wZ[kMaxNodes];
  const auto weightsOf = [&](const Axis& a, double value, double* w) {
    const double half = 0.5 * (a.hi - a.lo);
    const double s01 = a.nodes == 1 ? 0.0 : std::clamp((value - 0.5 * (a.lo + a.hi)) / half, -1.0, 1.0);
    chebyshevWeights(a.nodes, s01, w);
  };
  weightsOf(axes_[2], x[2], wT);
  weightsOf(axes_[3], x[3], wZ);
  thread_local std::vector<double> sum;
  sum.assign(Q, 0.0);
  for (int corner = 0; corner < 4; ++corner) {
    const bool upperA = corner & 1, upperB = corner & 2;
    if ((upperA && axes_[0].fine == 1) || (upperB && axes_[1].fine == 1)) continue;
    const double wAB = (upperA ? f[0] : 1 - f[0]) * (upperB ? f[1] : 1 - f[1]);
    if (wAB == 0) continue;
    const std::size_t base = (i0[0] + upperA) * stride[0] + (i0[1] + upperB) * stride[1];
    for (int t = 0; t < axes_[2].nodes; ++t) {
      for (int z = 0; z < axes_[3].nodes; ++z) {
        const double w = wAB * wT[t] * wZ[z];
        if (w == 0) continue;
        const double* v =
            &fine_[base + static_cast<std::size_t>(t) * stride[2] + static_cast<std::size_t>(z) * stride[3]];
        for (std::size_t q = 0; q < Q; ++q) sum[q] += w * v[q];
      }
    }
  }
  for (std::size_t c = 0; c < C; ++c) {
    tau[c] = std::exp(-sum[c] * length);
    L[c] = sum[C + c] * length;
  }
}

}  // namespace plenoscene
