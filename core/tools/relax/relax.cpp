#include "core/tools/relax/relax.h"

#include <algorithm>
#include <barrier>
#include <cmath>
#include <cstring>

#include "core/base/enum_names.h"
#include "core/base/error.h"
#include "core/geometry/decal_map.h"
#include "core/numerics/parallel.h"
#include "core/tools/relax/relax_region.h"
#include "core/tools/relax/relax_sweeps.h"

namespace sk {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr EnumName<RelaxSolver> kRelaxSolvers[] = {
    {RelaxSolver::explicit_sweeps, "explicit"}, {RelaxSolver::implicit_local_global, "implicit"}};

constexpr int kMinVerticesPerThread = 2048;

// Finite when x · 0 sums to 0 (NaN otherwise): one vectorised pass, unlike a test per value.
bool all_finite(const double* x, Eigen::Index count) {
  return (Eigen::Map<const Eigen::ArrayXd>(x, count) * 0.0).sum() == 0.0;
}

void check_finite(const Positions& x, const std::string& where) {
  if (!x.allFinite()) throw Error(where, "positions contain NaN or infinite values");
}

}  // namespace

RelaxSolver parse_relax_solver(const std::string& name, const std::string& where) {
  return parse_enum<RelaxSolver>(name, kRelaxSolvers, "relax solver", where);
}

const char* relax_solver_name(RelaxSolver solver) {
  return enum_name<RelaxSolver>(solver, kRelaxSolvers);
}

Relaxer::~Relaxer() = default;

Relaxer::Relaxer(TopologyPtr topology, const Positions& rest) : topology_(std::move(topology)) {
  const Topology& t = *topology_;
  const int n = t.num_vertices();
  if (rest.rows() != n)
    throw Error("relax rest", "has " + std::to_string(rest.rows()) + " vertices, topology has " +
                                  std::to_string(n));
  check_finite(rest, "relax rest");
  row_start_ = t.ring_start();
  neighbour_ = t.ring_vertices();
  const size_t entries = neighbour_.size();
  weight_.resize(entries);
  weighted_rest_edge_.resize(entries);
  rest_spoke_.resize(entries);
  rest_delta_.assign(n, Vector3d::Zero());
  rest_normal_.assign(n, Vector3d::Zero());
  rest_chart_delta_.assign(n, Vector2d::Zero());
  normal_weight_.assign(n, 0.0);
  closed_ring_.assign(n, 0);
  local_index_.assign(n, -1);
  std::vector<Vector3d> edges;
  for (int v = 0; v < n; ++v) {
    const DecalMap map = decal_map(t, rest, v);
    bool uniform = false;
    const std::vector<double> w = span_aware_weights(map, &uniform);
    const auto ring = t.ring(v);
    const int valence = static_cast<int>(ring.size());
    closed_ring_[v] = !t.is_boundary_vertex(v);
    uniform_fallbacks_ += uniform;
    edges.resize(valence);
    double spread = 0.0;
    for (int k = 0; k < valence; ++k) {
      const int e = row_start_[v] + k;
      edges[k] = (rest.row(ring[k]) - rest.row(v)).transpose();
      weight_[e] = w[k];
      weighted_rest_edge_[e] = w[k] * edges[k];
      rest_spoke_[e] = map.spokes[k];
      rest_delta_[v] += weighted_rest_edge_[e];
      rest_chart_delta_[v] += w[k] * map.spokes[k];
      spread += w[k] * edges[k].squaredNorm();
    }
    rest_normal_[v] = ring_normal(edges.data(), valence, closed_ring_[v]);
    // λ_i equal to the in-plane covariance scale keeps C_i well conditioned; on degenerate rings
    // (no normal) a tiny isotropic term still gives a unique rotation.
    normal_weight_[v] = 0.5 * spread;
  }
}

const Relaxer::Region& Relaxer::region_for(const VertexWeights& selection, bool pin_border) {
  // Bytewise: a weight that compares equal with other bits (−0) only rebuilds the same region.
  if (region_ && region_->pin_border == pin_border && region_->selection.size() == selection.size() &&
      std::memcmp(selection.data(), region_->selection.data(),
                  sizeof(double) * static_cast<size_t>(selection.size())) == 0)
    return *region_;
  const Topology& t = *topology_;
  const int n = t.num_vertices();
  region_ = std::make_unique<Region>();
  Region& r = *region_;
  r.selection = selection;
  r.pin_border = pin_border;
  for (int v = 0; v < n; ++v) {
    if (!(selection[v] > 0) || row_start_[v + 1] == row_start_[v]) continue;
    bool border = false;
    for (int j : t.ring(v)) border |= !(selection[j] > 0);
    if (border && pin_border) {
      ++r.pinned_border;
      continue;
    }
    local_index_[v] = static_cast<int>(r.vertices.size());
    r.vertices.push_back(v);
  }
  r.moving = static_cast<int>(r.vertices.size());
  r.row_start.reserve(r.moving + 1);
  r.row_start.push_back(0);
  for (int li = 0; li < r.moving; ++li) {
    const int v = r.vertices[li];
    for (int e = row_start_[v]; e < row_start_[v + 1]; ++e) {
      const int j = neighbour_[e];
      if (local_index_[j] < 0) {
        local_index_[j] = static_cast<int>(r.vertices.size());
        r.vertices.push_back(j);
      }
      r.col.push_back(local_index_[j]);
      r.weight.push_back(weight_[e]);
      r.weighted_rest_edge.push_back(weighted_rest_edge_[e]);
      r.rest_spoke.push_back(rest_spoke_[e]);
    }
    r.row_start.push_back(static_cast<int>(r.col.size()));
    r.rest_delta.push_back(rest_delta_[v]);
    r.rest_normal.push_back(rest_normal_[v]);
    r.rest_chart_delta.push_back(rest_chart_delta_[v]);
    r.normal_weight.push_back(normal_weight_[v]);
    r.strength.push_back(std::min(selection[v], 1.0));
    r.closed.push_back(closed_ring_[v]);
    int strongest = 0;
    for (int k = 1; k < row_start_[v + 1] - row_start_[v]; ++k)
      if (weight_[row_start_[v] + k] > weight_[row_start_[v] + strongest]) strongest = k;
    r.strongest.push_back(strongest);
  }
  for (int v : r.vertices) local_index_[v] = -1;
  return r;
}

void Relaxer::run_explicit(const Region& r, Buffers& x, const RelaxOptions& o,
                           RelaxStats& stats) {
  rotation_.resize(r.moving);
  target_.assign(r.moving + 1, Vector3d::Zero());  // + the padding entry of load_point()
  const int threads = team_size(o.threads, r.moving, kMinVerticesPerThread);
  std::vector<int> steps(threads, 0);
  std::barrier sync(threads);
  auto work = [&](int t) {
    const int begin = chunk_begin(r.moving, t, threads);
    const int end = chunk_begin(r.moving, t + 1, threads);
    for (int sweep = 0; sweep < o.iterations; ++sweep) {
      const double* in = x[sweep & 1].data();
      double* out = x[(sweep + 1) & 1].data();
      // With α = 0 the rotations do not enter the update (target stays 0).
      const bool refit = o.alpha > 0 && sweep % std::max(o.rotation_interval, 1) == 0;
      if (refit && o.volume == 0)
        steps[t] += refit_sweep(r, in, out, begin, end, o.alpha, o.step, sweep == 0,
                                rotation_.data(), target_.data());
      else if (refit || o.volume > 0)
        steps[t] += fitting_sweep(r, in, out, begin, end,
                                  {o.alpha, o.step, o.volume, refit, sweep == 0},
                                  rotation_.data(), target_.data());
      else
        plain_sweep(r, in, out, begin, end, target_.data(), o.step);
      sync.arrive_and_wait();
    }
  };
  run_team(threads, work);
  for (int s : steps) stats.rotation_steps += s;
  if (o.iterations % 2 == 1) std::swap(x[0], x[1]);
}

void Relaxer::relax_in_place(Positions& shape, const VertexWeights& selection,
                             const RelaxOptions& o, RelaxStats* stats_out) {
  const int n = topology_->num_vertices();
  if (shape.rows() != n)
    throw Error("relax mesh", "has " + std::to_string(shape.rows()) +
                                  " vertices, the rest has " + std::to_string(n));
  if (selection.size() != n)
    throw Error("relax selection", "has " + std::to_string(selection.size()) +
                                       " weights for " + std::to_string(n) + " vertices");
  if (!all_finite(selection.data(), selection.size()))
    throw Error("relax selection", "contains NaN or infinite weights");
  check_relax_options(o);
  const Region& region = region_for(selection, o.pin_border);
  RelaxStats stats;
  stats.moving_vertices = region.moving;
  stats.pinned_border_vertices = region.pinned_border;
  const size_t local = region.vertices.size();
  // The second buffer's moving rows are written by the first sweep before they are read.
  for (size_t buffer = 0; buffer < 2; ++buffer) {
    std::vector<double>& b = positions_[buffer];
    b.resize(3 * local + 1);
    for (size_t li = buffer == 0 ? 0 : static_cast<size_t>(region.moving); li < local; ++li)
      for (int c = 0; c < 3; ++c) b[3 * li + c] = shape(region.vertices[li], c);
    b.back() = 0.0;
  }
  if (!all_finite(positions_[0].data(), static_cast<Eigen::Index>(3 * local)))
    throw Error("relax mesh", "positions contain NaN or infinite values");
  if (region.moving > 0) {
    if (o.solver == RelaxSolver::implicit_local_global)
      run_implicit(region, positions_, o, stats);
    else
      run_explicit(region, positions_, o, stats);
    const std::vector<double>& x = positions_[0];
    if (!all_finite(x.data(), 3 * region.moving))
      throw Error("relax", "numerical failure (non-finite result)");
    for (int i = 0; i < region.moving; ++i)
      shape.row(region.vertices[i]) << x[3 * i], x[3 * i + 1], x[3 * i + 2];
  }
  if (stats_out) *stats_out = stats;
}

void check_relax_options(const RelaxOptions& o) {
  using namespace relax_settings;
  const double values[] = {double(o.iterations), o.step, o.alpha, o.volume,
                           double(o.implicit_steps), double(o.rotation_interval), double(o.threads)};
  const Setting* settings[] = {&iterations, &step, &alpha, &volume,
                               &implicit_steps, &rotation_interval, &threads};
  for (int i = 0; i < 7; ++i) check_setting("relax", *settings[i], values[i]);
}

Positions Relaxer::relax(const Positions& current, const VertexWeights& selection,
                         const RelaxOptions& options, RelaxStats* stats) {
  Positions result = current;
  relax_in_place(result, selection, options, stats);
  return result;
}

}  // namespace sk
