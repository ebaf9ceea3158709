#include "bandage.h"

#include <chrono>
#include <cmath>

#include "error.h"

namespace sk {
namespace {

using Clock = std::chrono::steady_clock;

Eigen::SparseMatrix<double> checked_energy_matrix(const Topology& topology, const Positions& rest,
                                                  const BandageOptions& options) {
  if (options.power < 1 || options.power > 3)
    throw Error("bandage", "power must be 1, 2 or 3 (got " + std::to_string(options.power) + ")");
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
}

bool BandageSolver::matches(const TopologyPtr& topology, const Positions& rest,
                            const BandageOptions& options) const {
  return topology == topology_ && options.power == options_.power &&
         options.laplacian == options_.laplacian && rest.rows() == rest_.rows() && rest == rest_;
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
    if (!result.row(v).allFinite())
      throw Error("bandage", "the solve produced NaN or Inf at vertex " + std::to_string(v) +
                                 " (degenerate rest mesh?); input left unchanged");
  }
  s.update = solve_stats.update;
  s.free_vertices = solve_stats.free_vertices;
  s.added = solve_stats.added;
  s.removed = solve_stats.removed;
  s.factor_ms = solve_stats.factor_ms;
  s.solve_ms = solve_stats.solve_ms;
  s.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Positions bandage(TopologyPtr topology, const Positions& rest, const Positions& current,
                  const VertexWeights& selection, const BandageOptions& options,
                  BandageStats* stats) {
  BandageSolver solver(std::move(topology), rest, options);
  return solver.solve(current, selection, stats);
}

}  // namespace sk
