// The explicit Relax sweeps, with GCC/Clang vector types for the ring gathers and the blocked
// rotation fits (and x86-64-v3 clones of them, core/base/cpu_clones.h).
#include "core/tools/relax/relax_sweeps.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

#include "core/base/cpu_clones.h"
#include "core/geometry/decal_map.h"
#include "core/numerics/rotation.h"

namespace sk {

using Eigen::Vector2d;
using Eigen::Vector3d;

Vector3d ring_normal(const Vector3d* edges, int n, bool closed) {
  Vector3d normal = Vector3d::Zero();
  for (int k = 0; k + 1 < n; ++k) normal += edges[k].cross(edges[k + 1]);
  if (closed && n > 2) normal += edges[n - 1].cross(edges[0]);
  const double length = normal.norm();
  return length > 0 && std::isfinite(length) ? Vector3d(normal / length) : Vector3d::Zero();
}

namespace {

constexpr int kFirstFitSteps = 40;   // first rotation fit, from the tangent-frame guess
constexpr int kWarmFitSteps = 1;     // later fits start from the previous sweep's rotation
constexpr double kFitTolerance = 1e-14;  // first fit: stop once a Newton turn is this small (rad)

// Barycentric (b1, b2) of the point of triangle (0, a, b) closest to t, with squared distance.
struct FanPoint {
  double distance2, b1, b2;
};

FanPoint closest_on_segment(const Vector2d& t, const Vector2d& p, const Vector2d& q, bool p_is_a,
                            bool segment_ab) {
  const Vector2d d = q - p;
  const double length2 = d.squaredNorm();
  const double s = length2 > 0 ? std::clamp((t - p).dot(d) / length2, 0.0, 1.0) : 0.0;
  const double distance2 = (p + s * d - t).squaredNorm();
  if (segment_ab) return {distance2, 1.0 - s, s};
  return p_is_a ? FanPoint{distance2, s, 0.0} : FanPoint{distance2, 0.0, s};
}

FanPoint closest_in_fan_triangle(const Vector2d& t, const Vector2d& a, const Vector2d& b) {
  const double det = a.x() * b.y() - a.y() * b.x();
  if (std::abs(det) > 1e-300) {
    const double b1 = (t.x() * b.y() - t.y() * b.x()) / det;
    const double b2 = (a.x() * t.y() - a.y() * t.x()) / det;
    if (b1 >= 0 && b2 >= 0 && b1 + b2 <= 1) return {0.0, b1, b2};
  }
  FanPoint best = closest_on_segment(t, Vector2d::Zero(), a, true, false);
  for (FanPoint c : {closest_on_segment(t, Vector2d::Zero(), b, false, false),
                     closest_on_segment(t, a, b, false, true)})
    if (c.distance2 < best.distance2) best = c;
  return best;
}

// The volume-preserving candidate offset: step in the current decal chart, lifted onto the fan.
Vector3d surface_step(const Vector3d* edges, int n, bool closed, const double* weight,
                      const Vector2d* rest_spoke, const Vector2d& rest_chart_delta, double alpha,
                      double step, Vector2d* chart) {
  const int gaps = closed ? n : n - 1;
  if (!flatten_ring(edges, n, closed, chart)) return Vector3d::Zero();
  Vector2d offset = Vector2d::Zero();
  double cross = 0.0, dot = 0.0;
  for (int k = 0; k < n; ++k) {
    offset += weight[k] * chart[k];
    cross += weight[k] * (rest_spoke[k].x() * chart[k].y() - rest_spoke[k].y() * chart[k].x());
    dot += weight[k] * rest_spoke[k].dot(chart[k]);
  }
  const double angle = std::atan2(cross, dot);
  const double cos_angle = std::cos(angle), sin_angle = std::sin(angle);
  const Vector2d rotated(cos_angle * rest_chart_delta.x() - sin_angle * rest_chart_delta.y(),
                         sin_angle * rest_chart_delta.x() + cos_angle * rest_chart_delta.y());
  const Vector2d target = step * (offset - alpha * rotated);
  FanPoint best{std::numeric_limits<double>::infinity(), 0.0, 0.0};
  int best_k = 0;
  for (int k = 0; k < gaps; ++k) {
    const FanPoint c = closest_in_fan_triangle(target, chart[k], chart[(k + 1) % n]);
    if (c.distance2 < best.distance2) best = c, best_k = k;
  }
  return best.b1 * edges[best_k] + best.b2 * edges[(best_k + 1) % n];
}

// A cheap starting rotation: the one taking the rest tangent frame (normal, strongest spoke) to
// the current one. Identity when either frame is degenerate.
Eigen::Matrix3d frame_guess(const Vector3d& rest_normal, const Vector3d& rest_spoke,
                            const Vector3d& normal, const Vector3d& spoke) {
  const Vector3d rest_t = rest_spoke - rest_spoke.dot(rest_normal) * rest_normal;
  const Vector3d t = spoke - spoke.dot(normal) * normal;
  if (rest_normal.isZero(0.0) || normal.isZero(0.0) || !(rest_t.norm() > 0) || !(t.norm() > 0))
    return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rest_frame, frame;
  rest_frame << rest_t.normalized(), rest_normal.cross(rest_t.normalized()), rest_normal;
  frame << t.normalized(), normal.cross(t.normalized()), normal;
  return frame * rest_frame.transpose();
}

// Refit sweeps without volume, in blocks of kBlock vertices: a pass over each ring (edges as
// 3-vectors) gathers δ_i, C_i and the ring normal into structure-of-arrays lanes; the normals,
// the first sweep's frame guess, the Newton steps (rotation_newton_step written lane-wise,
// branch-free, so it vectorises) and the update then run over the lanes.
constexpr int kBlock = 16;

struct FitLanes {
  double C[9][kBlock];  // column-major entries of C_i (without the normal term)
  double R[9][kBlock];  // column-major entries of R_i
  double normal[3][kBlock], rest_normal[3][kBlock], delta[3][kBlock], rest_delta[3][kBlock];
  double x[3][kBlock], lambda[kBlock], ridge[kBlock], gain[kBlock];
  double target[3][kBlock], out[3][kBlock];
  // First sweep: the strongest rest spoke (weighted) and the same spoke now, for the frame guess.
  double rest_spoke[3][kBlock], spoke[3][kBlock];
  std::int64_t steps[kBlock], active[kBlock];  // Newton steps; lane still iterating (0 / −1)
};

// Four lanes as a GCC/Clang vector (one AVX register, or two SSE2 ones): comparisons give 0 / −1
// masks that select without branches, and cannot be turned into traps.
// These file-local helpers never cross a library boundary, so GCC's note that AVX-sized vector
// arguments changed ABI (-Wpsabi) does not apply; it is reported at the end of the file, hence
// no push/pop.
#pragma GCC diagnostic ignored "-Wpsabi"
constexpr int kWidth = 4;
typedef double Lanes __attribute__((vector_size(32)));
typedef std::int64_t Mask __attribute__((vector_size(32)));
inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, const Lanes& v) { std::memcpy(p, &v, sizeof v); }
inline Mask load_mask(const std::int64_t* p) {
  Mask v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store_mask(std::int64_t* p, const Mask& v) { std::memcpy(p, &v, sizeof v); }
inline Lanes abs(const Lanes& v) { return v < 0.0 ? -v : v; }
inline Lanes max(const Lanes& a, const Lanes& b) { return a < b ? b : a; }

// Unit ring normals from the gathered sums (zero where the sum is zero or not finite), and the
// ridge that keeps C_i regular where either normal is missing.
inline void normalise_normals(FitLanes& b) {
  const double huge = std::numeric_limits<double>::max();
  const Lanes zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0};
  for (int l = 0; l < kBlock; l += kWidth) {
    Lanes n[3];
    for (int c = 0; c < 3; ++c) n[c] = load(&b.normal[c][l]);
    Lanes length;
    const Lanes length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    for (int k = 0; k < kWidth; ++k) length[k] = std::sqrt(length2[k]);
    const Mask valid = (length > 0.0) & (length <= huge);
    const Lanes divisor = valid ? length : one;
    for (int c = 0; c < 3; ++c) store(&b.normal[c][l], valid ? n[c] / divisor : zero);
    const Lanes ridge = load(&b.ridge[l]);
    store(&b.ridge[l], valid ? ridge : 1e-9 * load(&b.lambda[l]));
  }
}

// The unit tangent along `spoke` in the plane normal to the unit `normal` (zero lanes where the
// spoke has no tangential part).
inline void unit_tangent(const Lanes normal[3], const Lanes spoke[3], Lanes t[3], Mask& valid) {
  const Lanes along = spoke[0] * normal[0] + spoke[1] * normal[1] + spoke[2] * normal[2];
  for (int c = 0; c < 3; ++c) t[c] = spoke[c] - along * normal[c];
  Lanes length;
  const Lanes length2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
  for (int k = 0; k < kWidth; ++k) length[k] = std::sqrt(length2[k]);
  const Lanes one = {1.0, 1.0, 1.0, 1.0};
  valid &= length > 0.0;
  const Lanes divisor = valid ? length : one;
  for (int c = 0; c < 3; ++c) t[c] /= divisor;
}

// The first sweep's starting rotations, lane-wise: the rotation taking the rest tangent frame
// (normal, strongest spoke) to the current one; identity where either frame is degenerate.
// Needs the normals normalised.
inline void frame_guess_lanes(FitLanes& b) {
  const Lanes zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0};
  for (int l = 0; l < kBlock; l += kWidth) {
    Lanes rest_n[3], n[3], rest_s[3], s[3];
    for (int c = 0; c < 3; ++c) {
      rest_n[c] = load(&b.rest_normal[c][l]), n[c] = load(&b.normal[c][l]);
      rest_s[c] = load(&b.rest_spoke[c][l]), s[c] = load(&b.spoke[c][l]);
    }
    Mask valid = ((rest_n[0] != 0.0) | (rest_n[1] != 0.0) | (rest_n[2] != 0.0)) &
                 ((n[0] != 0.0) | (n[1] != 0.0) | (n[2] != 0.0));
    Lanes rest_t[3], t[3];
    unit_tangent(rest_n, rest_s, rest_t, valid);
    unit_tangent(n, s, t, valid);
    const Lanes rest_b[3] = {rest_n[1] * rest_t[2] - rest_n[2] * rest_t[1],
                             rest_n[2] * rest_t[0] - rest_n[0] * rest_t[2],
                             rest_n[0] * rest_t[1] - rest_n[1] * rest_t[0]};
    const Lanes bt[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                         n[0] * t[1] - n[1] * t[0]};
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        const Lanes R = t[r] * rest_t[c] + bt[r] * rest_b[c] + n[r] * rest_n[c];
        store(&b.R[3 * c + r][l], valid ? R : r == c ? one : zero);
      }
  }
}

// Up to max_steps Newton steps per lane; a lane stops (R frozen) after a non-finite step or one
// below kFitTolerance, exactly like the scalar loop. Then target = α R δ̄ and the update.
SK_X86_64_V3_CLONES
void fit_lanes(FitLanes& b, int lanes, double alpha, bool first) {
  normalise_normals(b);
  if (first) frame_guess_lanes(b);
  const int max_steps = first ? kFirstFitSteps : kWarmFitSteps;
  double C[9][kBlock];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      for (int l = 0; l < kBlock; ++l)
        C[3 * c + r][l] = b.C[3 * c + r][l] + b.lambda[l] * b.normal[r][l] * b.rest_normal[c][l];
  for (int l = 0; l < kBlock; ++l) {
    C[0][l] += b.ridge[l], C[4][l] += b.ridge[l], C[8][l] += b.ridge[l];
    b.steps[l] = 0, b.active[l] = l < lanes ? -1 : 0;
  }
  for (int step = 0; step < max_steps; ++step) {
    Mask any_active = {0, 0, 0, 0};
    for (int l = 0; l < kBlock; l += kWidth) {
      const Mask was_active = load_mask(&b.active[l]);
      if (!(was_active[0] | was_active[1] | was_active[2] | was_active[3])) continue;
      Lanes R[9];
      for (int e = 0; e < 9; ++e) R[e] = load(&b.R[e][l]);
      Lanes Cl[9];
      for (int e = 0; e < 9; ++e) Cl[e] = load(&C[e][l]);
      Lanes P[3][3];  // P = C Rᵀ
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          P[r][c] = Cl[r] * R[c] + Cl[3 + r] * R[3 + c] + Cl[6 + r] * R[6 + c];
      const Lanes ax = 0.5 * (P[2][1] - P[1][2]), ay = 0.5 * (P[0][2] - P[2][0]),
                  az = 0.5 * (P[1][0] - P[0][1]);
      const Lanes trace = P[0][0] + P[1][1] + P[2][2];
      const Lanes h00 = trace - P[0][0], h11 = trace - P[1][1], h22 = trace - P[2][2];
      const Lanes h01 = -0.5 * (P[0][1] + P[1][0]), h02 = -0.5 * (P[0][2] + P[2][0]),
                  h12 = -0.5 * (P[1][2] + P[2][1]);
      const Lanes c00 = h11 * h22 - h12 * h12, c01 = h02 * h12 - h01 * h22,
                  c02 = h01 * h12 - h02 * h11;
      const Lanes det = h00 * c00 + h01 * c01 + h02 * c02;
      const Lanes minor2 = h00 * h11 - h01 * h01;
      const Lanes scale = max(max(abs(h00), abs(h11)), abs(h22));
      const Mask newton = (h00 > 0.0) & (minor2 > 0.0) & (det > 1e-12 * scale * scale * scale);
      const Lanes c11 = h00 * h22 - h02 * h02, c12 = h01 * h02 - h00 * h12, c22 = minor2;
      const Lanes zero = {0.0, 0.0, 0.0, 0.0};
      // One division: 2 / det for the Newton lanes, 2 / |tr| for the gradient fallback.
      const Lanes quotient = 2.0 / (newton ? det : abs(trace) + 1e-300);
      const Lanes f = newton ? quotient : zero, g = newton ? zero : quotient;
      const Lanes wx = f * (c00 * ax + c01 * ay + c02 * az) + g * ax;
      const Lanes wy = f * (c01 * ax + c11 * ay + c12 * az) + g * ay;
      const Lanes wz = f * (c02 * ax + c12 * ay + c22 * az) + g * az;
      const double huge = std::numeric_limits<double>::max();
      const Mask finite = (abs(wx) <= huge) & (abs(wy) <= huge) & (abs(wz) <= huge);
      const Mask apply = finite & was_active;
      const Lanes vx = apply ? 0.5 * wx : zero, vy = apply ? 0.5 * wy : zero,
                  vz = apply ? 0.5 * wz : zero;
      const Lanes s = 2.0 / (1.0 + vx * vx + vy * vy + vz * vz);
      const Lanes T[3][3] = {
          {1.0 - s * (vy * vy + vz * vz), s * (vx * vy - vz), s * (vx * vz + vy)},
          {s * (vx * vy + vz), 1.0 - s * (vx * vx + vz * vz), s * (vy * vz - vx)},
          {s * (vx * vz - vy), s * (vy * vz + vx), 1.0 - s * (vx * vx + vy * vy)}};
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
          const Lanes turned =
              T[r][0] * R[3 * c] + T[r][1] * R[3 * c + 1] + T[r][2] * R[3 * c + 2];
          store(&b.R[3 * c + r][l], apply ? turned : R[3 * c + r]);
        }
      const Lanes turn2 = wx * wx + wy * wy + wz * wz;
      store_mask(&b.steps[l], load_mask(&b.steps[l]) + (apply & 1));  // masks are 0 / −1
      const Mask active = apply & (turn2 >= kFitTolerance * kFitTolerance);
      store_mask(&b.active[l], active);
      any_active |= active;
    }
    if (!(any_active[0] | any_active[1] | any_active[2] | any_active[3])) break;
  }
  for (int r = 0; r < 3; ++r)
    for (int l = 0; l < kBlock; ++l) {
      const double t = alpha * (b.R[r][l] * b.rest_delta[0][l] + b.R[3 + r][l] * b.rest_delta[1][l] +
                                b.R[6 + r][l] * b.rest_delta[2][l]);
      b.target[r][l] = t;
      b.out[r][l] = b.x[r][l] + b.gain[l] * (b.delta[r][l] - t);
    }
}

// x, y, z of a point in lanes 0–2 (one load; lane 3 holds whatever follows, so the arrays read
// this way keep one padding entry at their end, see Relaxer::Buffers).
inline Lanes load_point(const double* p) { return load(p); }
inline Lanes yzx(const Lanes& v) { return __builtin_shufflevector(v, v, 1, 2, 0, 3); }
// a × b with its components in the order z, x, y (yzx() puts them back), from a, b and their yzx()
// turns: a chain of cross products turns each vector once instead of twice per product.
inline Lanes turned_cross(const Lanes& a, const Lanes& a_yzx, const Lanes& b, const Lanes& b_yzx) {
  return a * b_yzx - a_yzx * b;
}

// Gathers lane l of the block from vertex i: one pass over the ring for δ_i, C_i and the
// (unnormalised) ring normal, each edge a vector; R_i from the previous sweep, or in the first
// sweep the frame guess.
[[gnu::always_inline]] inline void gather_lane(const Relaxer::Region& r, const double* in, int i,
                                               int l, bool first, const Eigen::Matrix3d* rotation,
                                               FitLanes& b) {
  const Lanes xi = load_point(in + 3 * i);
  const Lanes zero = {0.0, 0.0, 0.0, 0.0};
  Lanes d = zero, C[3] = {zero, zero, zero}, turned_n = zero;
  Lanes previous = zero, previous_yzx = zero, e0 = zero, e0_yzx = zero;
  const int row = r.row_start[i], valence = r.row_start[i + 1] - row;
  for (int k = 0; k < valence; ++k) {
    const Lanes e = load_point(in + 3 * r.col[row + k]) - xi, e_yzx = yzx(e);
    const double* u = r.weighted_rest_edge[row + k].data();
    d += r.weight[row + k] * e;
    for (int c = 0; c < 3; ++c) C[c] += e * u[c];  // column c of Σ e ūᵀ
    if (k == 0) e0 = e, e0_yzx = e_yzx;
    else turned_n += turned_cross(previous, previous_yzx, e, e_yzx);
    previous = e, previous_yzx = e_yzx;
  }
  if (r.closed[i] && valence > 2) turned_n += turned_cross(previous, previous_yzx, e0, e0_yzx);
  const Lanes n = yzx(turned_n);
  const double x0 = xi[0], x1 = xi[1], x2 = xi[2];
  for (int c = 0; c < 3; ++c)
    for (int q = 0; q < 3; ++q) b.C[3 * c + q][l] = C[c][q];
  const Vector3d& rest_normal = r.rest_normal[i];
  if (first) {
    const int strongest = row + r.strongest[i];
    const Lanes spoke = load_point(in + 3 * r.col[strongest]) - xi;
    for (int c = 0; c < 3; ++c)
      b.spoke[c][l] = spoke[c], b.rest_spoke[c][l] = r.weighted_rest_edge[strongest][c];
  } else {
    for (int e = 0; e < 9; ++e) b.R[e][l] = rotation[i](e);
  }
  for (int c = 0; c < 3; ++c) {
    b.normal[c][l] = n[c];
    b.rest_normal[c][l] = rest_normal[c];
    b.delta[c][l] = d[c];
    b.rest_delta[c][l] = r.rest_delta[i][c];
  }
  b.x[0][l] = x0, b.x[1][l] = x1, b.x[2][l] = x2;
  b.lambda[l] = r.normal_weight[i];
  b.ridge[l] = rest_normal.isZero(0.0) ? 1e-9 * r.normal_weight[i] : 0.0;
}

}  // namespace

// The sweeps between rotation refits: only δ_i and the update, one pass over the CSR, each edge
// a vector.
SK_X86_64_V3_CLONES
void plain_sweep(const Relaxer::Region& r, const double* in, double* __restrict out, int begin,
                 int end, const Vector3d* target, double step) {
  const int* row_start = r.row_start.data();
  const int* col = r.col.data();
  const double* weight = r.weight.data();
  const double* strength = r.strength.data();
  const Lanes zero = {0.0, 0.0, 0.0, 0.0};
  for (int i = begin; i < end; ++i) {
    const Lanes xi = load_point(in + 3 * i);
    Lanes d = zero;
    for (int e = row_start[i]; e < row_start[i + 1]; ++e)
      d += weight[e] * (load_point(in + 3 * col[e]) - xi);
    const Lanes moved = xi + strength[i] * step * (d - load_point(target[i].data()));
    for (int c = 0; c < 3; ++c) out[3 * i + c] = moved[c];
  }
}

// Refit and/or volume sweeps: edges, δ_i, C_i and the ring normal in one pass over the ring, the
// rotation Newton step(s), then the update. Returns the Newton steps taken.
int fitting_sweep(const Relaxer::Region& r, const double* in, double* __restrict out, int begin,
                  int end, const SweepSettings& o, Eigen::Matrix3d* rotation, Vector3d* target) {
  int steps = 0;
  std::vector<Vector3d> edges;
  std::vector<Vector2d> chart;
  const bool volume = o.volume > 0;
  for (int i = begin; i < end; ++i) {
    const Vector3d xi(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
    const int row = r.row_start[i], valence = r.row_start[i + 1] - row;
    if (volume) edges.resize(valence);
    Vector3d delta = Vector3d::Zero(), normal = Vector3d::Zero();
    Vector3d first_edge = Vector3d::Zero(), previous = Vector3d::Zero();
    Vector3d strongest_edge = Vector3d::Zero();
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int k = 0; k < valence; ++k) {
      const int e = row + k;
      const double* xj = in + 3 * r.col[e];
      const Vector3d edge(xj[0] - xi.x(), xj[1] - xi.y(), xj[2] - xi.z());
      delta += r.weight[e] * edge;
      if (volume) edges[k] = edge;
      if (!o.refit) continue;
      C.noalias() += edge * r.weighted_rest_edge[e].transpose();
      if (k == 0)
        first_edge = edge;
      else
        normal += previous.cross(edge);
      previous = edge;
      if (k == r.strongest[i]) strongest_edge = edge;
    }
    if (o.refit) {
      if (r.closed[i] && valence > 2) normal += previous.cross(first_edge);
      const double length = normal.norm();
      normal = length > 0 && std::isfinite(length) ? Vector3d(normal / length) : Vector3d::Zero();
      C.noalias() += r.normal_weight[i] * normal * r.rest_normal[i].transpose();
      if (r.rest_normal[i].isZero(0.0) || normal.isZero(0.0))
        C.diagonal().array() += 1e-9 * r.normal_weight[i];
      Eigen::Matrix3d& R = rotation[i];
      if (o.first) {
        R = frame_guess(r.rest_normal[i], r.weighted_rest_edge[row + r.strongest[i]], normal,
                        strongest_edge);
        for (int s = 0; s < kFirstFitSteps; ++s) {
          const double turn = rotation_newton_step(C, R);
          if (turn < 0) break;
          ++steps;
          if (turn < kFitTolerance) break;
        }
      } else {
        for (int s = 0; s < kWarmFitSteps; ++s) {
          if (rotation_newton_step(C, R) < 0) break;
          ++steps;
        }
      }
      target[i] = o.alpha * (R * r.rest_delta[i]);
    }
    Vector3d move = o.step * (delta - target[i]);
    if (volume) {
      chart.resize(valence);
      const Vector3d lifted =
          surface_step(edges.data(), valence, r.closed[i], &r.weight[row], &r.rest_spoke[row],
                       r.rest_chart_delta[i], o.alpha, o.step, chart.data());
      move = (1.0 - o.volume) * move + o.volume * lifted;
    }
    Eigen::Map<Vector3d>(out + 3 * i) = xi + r.strength[i] * move;
  }
  return steps;
}

SK_X86_64_V3_CLONES
int refit_sweep(const Relaxer::Region& r, const double* in, double* __restrict out, int begin,
                int end, double alpha, double step, bool first, Eigen::Matrix3d* rotation,
                Vector3d* target) {
  int steps = 0;
  FitLanes b{};
  for (int block = begin; block < end; block += kBlock) {
    const int lanes = std::min(kBlock, end - block);
    for (int l = 0; l < lanes; ++l) {
      gather_lane(r, in, block + l, l, first, rotation, b);
      b.gain[l] = r.strength[block + l] * step;
    }
    fit_lanes(b, lanes, alpha, first);
    for (int l = 0; l < lanes; ++l) {
      const int i = block + l;
      for (int e = 0; e < 9; ++e) rotation[i](e) = b.R[e][l];
      for (int c = 0; c < 3; ++c) target[i][c] = b.target[c][l], out[3 * i + c] = b.out[c][l];
      steps += b.steps[l];
    }
  }
  return steps;
}

}  // namespace sk
