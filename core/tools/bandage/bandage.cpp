#include "core/tools/bandage/bandage.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "core/base/error.h"
#include "core/tools/solver_cache.h"

namespace sk {
namespace {

using Clock = std::chrono::steady_clock;

Eigen::SparseMatrix<double> checked_energy_matrix(const Topology& topology, const Positions& rest,
                                                  const BandageOptions& options) {
  check_bandage_options(options);
  if (rest.rows() != topology.num_vertices())
    throw Error("rest", "has " + std::to_string(rest.rows()) + " vertices but the mesh has " +
                            std::to_string(topology.num_vertices()));
  if (!rest.allFinite()) throw Error("rest", "positions contain NaN or Inf");
  // Scaling the rest by s scales K by 1 and M by s², hence A by s^(2−2k): the same minimiser.
  // A unit-diagonal rest keeps M and the powers of M⁻¹ in A representable at any scale.
  const Positions unit_rest = normalize_to_unit_diagonal(rest).positions;
  return bandage_energy_matrix(build_laplacian(topology, unit_rest, options.laplacian),
                               options.power);
}

// Validates the input and collects the free vertices in one pass (this O(n) scan is most of the
// solve-only cost for small regions on large meshes).
std::vector<int> checked_free_vertices(const Positions& current, const VertexWeights& selection,
                                       int n) {
  if (current.rows() != n)
    throw Error("positions", "have " + std::to_string(current.rows()) +
                                 " vertices but the mesh has " + std::to_string(n));
  if (selection.size() != n)
    throw Error("selection", "has " + std::to_string(selection.size()) +
                                 " weights but the mesh has " + std::to_string(n) + " vertices");
  std::vector<int> free;
  for (int v = 0; v < n; ++v) {
    const double w = selection(v);
    if (w == 0.0) continue;
    if (!(w > 0.0 && w <= 1.0))
      throw Error("selection", "weight of vertex " + std::to_string(v) + " is not in [0, 1]");
    if (!current.row(v).allFinite())
      throw Error("positions", "vertex " + std::to_string(v) + " is NaN or Inf");
    free.push_back(v);
  }
  return free;
}

// Coefficients (constant first) of face_six_volume() as a cubic in λ when every vertex v moves to
// x.row(v) + λ direction.row(v): each fan triangle's determinant expanded by multilinearity.
std::array<double, 4> six_volume_cubic(std::span<const int> face, const Positions& x,
                                       const Positions& direction) {
  const Eigen::RowVector3d a = x.row(face[0]), da = direction.row(face[0]);
  std::array<double, 4> cubic{0, 0, 0, 0};
  for (size_t k = 1; k + 1 < face.size(); ++k) {
    const Eigen::RowVector3d b = x.row(face[k]), c = x.row(face[k + 1]);
    const Eigen::RowVector3d db = direction.row(face[k]), dc = direction.row(face[k + 1]);
    const Eigen::RowVector3d bc = b.cross(c), dbdc = db.cross(dc);
    const Eigen::RowVector3d mixed = db.cross(c) + b.cross(dc);
    cubic[0] += a.dot(bc);
    cubic[1] += da.dot(bc) + a.dot(mixed);
    cubic[2] += a.dot(dbdc) + da.dot(mixed);
    cubic[3] += da.dot(dbdc);
  }
  return cubic;
}

// Adds ∂(6V)/∂x of a polygon's fan triangles to the rows of `gradient`.
void add_six_volume_gradient(std::span<const int> face, const Positions& x, Positions& gradient) {
  const Eigen::RowVector3d a = x.row(face[0]);
  for (size_t k = 1; k + 1 < face.size(); ++k) {
    const Eigen::RowVector3d b = x.row(face[k]), c = x.row(face[k + 1]);
    gradient.row(face[0]) += b.cross(c);
    gradient.row(face[k]) += c.cross(a);
    gradient.row(face[k + 1]) += a.cross(b);
  }
}

// Signed volume of each connected component (a face counts for the component of its vertices).
std::vector<double> component_volumes(const Topology& t, const Positions& x) {
  std::vector<double> volume(static_cast<size_t>(t.num_components()), 0.0);
  for (int f = 0; f < t.num_faces(); ++f) {
    const auto face = t.face(f);
    volume[static_cast<size_t>(t.component()[static_cast<size_t>(face[0])])] +=
        face_six_volume(face, x) / 6.0;
  }
  return volume;
}

// The faces with a free vertex: the only ones whose volume the fill changes.
std::vector<int> faces_touching(const Topology& t, std::span<const int> free) {
  std::vector<char> taken(static_cast<size_t>(t.num_faces()), 0);
  std::vector<int> faces;
  for (int v : free)
    for (int f : t.vertex_faces(v))
      if (!taken[static_cast<size_t>(f)]) {
        taken[static_cast<size_t>(f)] = 1;
        faces.push_back(f);
      }
  return faces;
}

// The rows `free` of x, in that order.
Positions fit_rows(std::span<const int> free, const Positions& x) {
  Positions rows(static_cast<Eigen::Index>(free.size()), 3);
  for (size_t i = 0; i < free.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = x.row(free[i]);
  return rows;
}

// State of one keep-volume fit: the plain fill of the free rows, the touched faces and components,
// and per component the amplitude along the current direction and the volume it reaches.
struct VolumeFit {
  const Topology& topology;
  std::span<const int> free;
  std::vector<int> faces;     // faces touching the free set
  std::vector<char> restore;  // per component: closed and touched, so its volume is restored
  Positions filled;           // rows of the free set after the plain fill
  std::vector<double> filled_volume, volume, amplitude;
  std::vector<double> filled_touching;  // per component: 6 × volume of `faces` after the fill

  size_t component_of(int v) const {
    return static_cast<size_t>(topology.component()[static_cast<size_t>(v)]);
  }
  void put_back(Positions& x) const {
    for (size_t i = 0; i < free.size(); ++i)
      x.row(free[i]) = filled.row(static_cast<Eigen::Index>(i));
  }
  void move(const Positions& direction, Positions& x) const {
    for (size_t i = 0; i < free.size(); ++i)
      x.row(free[i]) = filled.row(static_cast<Eigen::Index>(i)) +
                       amplitude[component_of(free[i])] * direction.row(free[i]);
  }

  // Per component: 6 × the volume of `faces` at x.
  std::vector<double> touching_six_volumes(const Positions& x) const {
    std::vector<double> six_volumes(restore.size(), 0.0);
    for (int f : faces)
      six_volumes[component_of(topology.face(f)[0])] += face_six_volume(topology.face(f), x);
    return six_volumes;
  }

  // Amplitudes of x = filled + λ_c direction that give every restored component its target
  // volume to 1e-12, then x moved there; false if that fails or needs a move longer than `reach`.
  // The volume along a direction is a cubic in λ_c (one pass over the faces for its
  // coefficients); Newton on it starts from the previous direction's amplitudes, which the next
  // direction barely changes.
  bool fit_amplitudes(const Positions& direction, const std::vector<double>& target, Positions& x,
                      double reach) {
    if (amplitude.size() != restore.size()) amplitude.assign(restore.size(), 0.0);
    volume = filled_volume;
    put_back(x);
    std::vector<std::array<double, 4>> cubic(restore.size(), {0, 0, 0, 0});
    for (int f : faces) {
      const auto face_cubic = six_volume_cubic(topology.face(f), x, direction);
      auto& sum = cubic[component_of(topology.face(f)[0])];
      for (int p = 0; p < 4; ++p) sum[p] += face_cubic[p];
    }
    for (size_t c = 0; c < restore.size(); ++c)
      if (restore[c] && !fit_cubic(cubic[c], filled_volume[c] - filled_touching[c] / 6.0,
                                   target[c], amplitude[c], volume[c]))
        return false;
    move(direction, x);
    return largest_move(direction) <= reach;
  }
  // Newton on volume(λ) = base + cubic(λ) / 6 = target from λ; false if it does not converge.
  static bool fit_cubic(const std::array<double, 4>& p, double base, double target, double& lambda,
                        double& volume) {
    for (int step = 0; step < 30; ++step) {
      volume = base + (p[0] + lambda * (p[1] + lambda * (p[2] + lambda * p[3]))) / 6.0;
      const double residual = volume - target;
      if (std::abs(residual) <= 1e-12 * std::abs(target)) return true;
      const double slope = (p[1] + lambda * (2 * p[2] + lambda * 3 * p[3])) / 6.0;
      lambda -= residual / slope;
      if (!std::isfinite(lambda)) return false;
    }
    return false;
  }
  double largest_move(const Positions& direction) const {
    double largest = 0;
    for (int v : free)
      largest = std::max(largest, std::abs(amplitude[component_of(v)]) * direction.row(v).norm());
    return largest;
  }
};

}  // namespace

Eigen::SparseMatrix<double> bandage_energy_matrix(const Laplacian& laplacian, int power) {
  const Eigen::SparseMatrix<double>& K = laplacian.stiffness;
  // Isolated vertices have zero mass and an empty row of K: their inverse mass is irrelevant.
  // Degenerate (zero-area) neighbourhoods get a tiny floor so M⁻¹ stays finite.
  const double floor = 1e-12 * std::max(laplacian.mass.mean(), 1e-300);
  const Eigen::VectorXd inverse_mass =
      laplacian.mass.unaryExpr([floor](double m) { return 1.0 / std::max(m, floor); });
  Eigen::SparseMatrix<double> A = K;
  for (int p = 1; p < power; ++p) {
    Eigen::SparseMatrix<double> scaled = inverse_mass.asDiagonal() * A;
    A = K * scaled;
  }
  // Exact symmetry (CHOLMOD reads one triangle, the right-hand side the other).
  Eigen::SparseMatrix<double> At = A.transpose();
  Eigen::SparseMatrix<double> symmetric = 0.5 * (A + At);
  symmetric.makeCompressed();
  return symmetric;
}

BandageSolver::BandageSolver(TopologyPtr topology, const Positions& rest, BandageOptions options)
    : topology_(std::move(topology)),
      rest_(rest),
      options_(options),
      solver_(checked_energy_matrix(*topology_, rest, options)) {
  component_size_.assign(static_cast<size_t>(topology_->num_components()), 0);
  for (int c : topology_->component()) ++component_size_[static_cast<size_t>(c)];
  component_rest_volume_ = component_volumes(*topology_, rest_);
  rest_diagonal_ = bounding_box_diagonal(rest_);
  component_closed_.assign(component_size_.size(), 1);
  for (int v = 0; v < topology_->num_vertices(); ++v)
    if (topology_->is_boundary_vertex(v))
      component_closed_[static_cast<size_t>(topology_->component()[static_cast<size_t>(v)])] = 0;
}

bool BandageSolver::matches(const TopologyPtr& topology, const Positions& rest,
                            const BandageOptions& options) const {
  return topology == topology_ &&
         precompute_serves(kBandageSettings, setting_values(options_), setting_values(options)) &&
         rest.rows() == rest_.rows() && rest == rest_;
}

void check_bandage_options(const BandageOptions& options) {
  check_setting("bandage", bandage_settings::power, options.power);
}

std::vector<double> setting_values(const BandageOptions& options) {
  static_assert(std::size(kBandageSettings) == 3, "one value per setting, in table order");
  return {double(options.power), double(options.laplacian), double(options.keep_volume)};
}

void BandageSolver::check_components(std::span<const int> free) const {
  std::vector<int> free_count(component_size_.size(), 0);
  const auto& component = topology_->component();
  for (int v : free) ++free_count[static_cast<size_t>(component[static_cast<size_t>(v)])];
  for (size_t c = 0; c < free_count.size(); ++c) {
    if (free_count[c] < component_size_[c]) continue;
    int first = 0;
    while (component[static_cast<size_t>(first)] != static_cast<int>(c)) ++first;
    throw Error("selection",
                "covers all " + std::to_string(component_size_[c]) + " vertices of connected " +
                    "component " + std::to_string(c) + " (the one containing vertex " +
                    std::to_string(first) + "); leave at least one vertex of it unselected so " +
                    "the fill has something to attach to");
  }
}

Positions BandageSolver::solve(const Positions& current, const VertexWeights& selection,
                               BandageStats* stats) {
  Positions result;
  solve(current, selection, result, stats);
  return result;
}

void BandageSolver::solve(const Positions& current, const VertexWeights& selection,
                          Positions& result, BandageStats* stats) {
  const auto start = Clock::now();
  BandageStats local_stats;
  BandageStats& s = stats ? *stats : local_stats;
  s = BandageStats{};
  const std::vector<int> free = checked_free_vertices(current, selection, topology_->num_vertices());
  result = current;
  if (free.empty()) {
    s.message = "empty selection: nothing to bandage, positions unchanged";
    return;
  }
  check_components(free);
  DirichletStats solve_stats;
  try {
    solver_.solve(free, current, result, &solve_stats);
  } catch (const std::runtime_error& e) {
    throw Error("bandage", e.what());
  }
  for (int v : free) {
    const double w = selection(v);
    if (w < 1.0) result.row(v) = w * result.row(v) + (1.0 - w) * current.row(v);
  }
  if (options_.keep_volume) restore_rest_volume(free, selection, result, s);
  for (int v : free)
    if (!result.row(v).allFinite())
      throw Error("bandage", "the solve produced NaN or Inf at vertex " + std::to_string(v) +
                                 " (degenerate rest mesh?); input left unchanged");
  s.update = solve_stats.update;
  s.free_vertices = solve_stats.free_vertices;
  s.added = solve_stats.added;
  s.removed = solve_stats.removed;
  s.region_vertices = solve_stats.region_vertices;
  s.factor_entries = solve_stats.factor_entries;
  s.factor_ms = solve_stats.factor_ms;
  s.solve_ms = solve_stats.solve_ms;
  s.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Keep volume solves min ‖LX‖² subject to V_c(X) = rest V_c for every touched closed component c.
// Its optimality condition says the correction from the plain fill is λ_c A_FF⁻¹ ∇V_F(X), so
// each outer step recomputes that direction at the current X (one back-substitution) and finds
// the amplitudes that give the exact rest volumes along it (V is cubic in λ_c). Only the faces
// touching F change volume, so fitting a direction costs one pass over those faces.
void BandageSolver::restore_rest_volume(std::span<const int> free, const VertexWeights& selection,
                                        Positions& result, BandageStats& s) {
  const Topology& t = *topology_;
  std::vector<char> restore = closed_touched_components(free, s.message);
  if (std::find(restore.begin(), restore.end(), 1) == restore.end()) return;
  VolumeFit fit{t, free, faces_touching(t, free), std::move(restore), fit_rows(free, result),
                component_volumes(t, result), {}, {}, {}};
  fit.filled_touching = fit.touching_six_volumes(result);
  const double reach = rest_diagonal_;
  // Reused n×3 buffers, zero outside the rows this call touches (reset below before returning),
  // so a call costs O(|F|) there instead of two fresh 4.8 MB pages-faulting allocations at 200k.
  Positions& gradient = volume_gradient_;
  Positions& direction = volume_direction_;
  if (gradient.rows() != result.rows()) gradient = direction = Positions::Zero(result.rows(), 3);
  const auto clear_gradient = [&] {
    for (int f : fit.faces)
      for (int v : t.face(f)) gradient.row(v).setZero();
  };
  const auto clear_buffers = [&] {
    clear_gradient();
    for (int v : free) direction.row(v).setZero();
  };
  bool settled = false;
  for (int step = 0; step < 8 && !settled; ++step) {
    ++s.volume_steps;
    const Positions previous = fit_rows(free, result);
    clear_gradient();
    for (int f : fit.faces) add_six_volume_gradient(t.face(f), result, gradient);
    solver_.solve_free_rhs(gradient, direction);
    for (int v : free) direction.row(v) *= fit.restore[fit.component_of(v)] ? selection(v) : 0.0;
    if (!fit.fit_amplitudes(direction, component_rest_volume_, result, reach)) {
      clear_buffers();
      fit.put_back(result);
      s.message = "keep volume: the painted region cannot restore the rest volume without moving "
                  "farther than the mesh is wide; paint a larger region. Left as filled";
      return;
    }
    // The volume is exact after every step; the steps only refine the shape towards the
    // constrained optimum (they contract by 0.05–0.5 per step), 1e-7 of the mesh size is enough.
    settled = (fit_rows(free, result) - previous).cwiseAbs().maxCoeff() <= 1e-7 * reach;
  }
  clear_buffers();
  for (size_t c = 0; c < fit.restore.size(); ++c)
    if (fit.restore[c])
      s.volume_change += (fit.volume[c] - fit.filled_volume[c]) / component_rest_volume_[c];
}

std::vector<char> BandageSolver::closed_touched_components(std::span<const int> free,
                                                           std::string& message) const {
  std::vector<char> touched(component_size_.size(), 0);
  const auto& component = topology_->component();
  for (int v : free) touched[static_cast<size_t>(component[static_cast<size_t>(v)])] = 1;
  for (size_t c = 0; c < touched.size(); ++c)
    if (touched[c] && !component_closed_[c]) {
      touched[c] = 0;
      message = "keep volume: component " + std::to_string(c) +
                " is open (it encloses no volume); left as filled";
    }
  return touched;
}

Positions bandage(TopologyPtr topology, const Positions& rest, const Positions& current,
                  const VertexWeights& selection, const BandageOptions& options,
                  BandageStats* stats) {
  BandageSolver solver(std::move(topology), rest, options);
  return solver.solve(current, selection, stats);
}

}  // namespace sk
