#include "core/tools/transfer/transfer.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>
#include <utility>

#include "core/base/cpu_clones.h"
#include "core/base/enum_names.h"
#include "core/base/error.h"
#include "core/numerics/parallel.h"
#include "core/numerics/rotation.h"
#include "core/numerics/sparse_cholesky.h"

namespace sk {

// Transfer's factors: simplicial LDLᵀ, AMD.
constexpr CholeskyOptions kSimplicial{false, true, false};

namespace detail {

struct TransferTargetData {
  TopologyPtr topology;
  Positions rest;
  std::vector<double> face_weight;  // 1, or 0 for a degenerate target face
  int num_degenerate_faces = 0;
  std::vector<int> component;  // per vertex, over the weighted face graph
  int num_components = 0;
  std::vector<int> pinned_vertex;  // per component: the vertex held at u = 0 in the solve
  // Target rest edge vectors, 3 per corner slot (slot = face_start[f] + k is edge k of f).
  Eigen::Matrix3Xd rest_edges;
  Eigen::Matrix3Xd rest_normals;  // per face √area·n̂ (the augmentation column)
  Eigen::SparseMatrix<double> laplacian;  // K, lower triangle
  // K with one row/column pinned per component. Simplicial: the mesh Laplacian's supernodes are
  // too small for BLAS-3, and its blocked in-place solve serves many sculpts per pass.
  SparseCholesky factor{kSimplicial};
};

}  // namespace detail

struct TransferTargetAccess {
  static const detail::TransferTargetData& of(const TransferTarget& t) { return *t.data_; }
};

namespace {

using TargetData = detail::TransferTargetData;

// Face and vertex loops run in parallel from this many items per thread.
constexpr int kMinItemsPerThread = 4096;

// The augmentation column √area·n̂ = a/√|a| of a polygon with vector area a (zero if flat).
Eigen::Vector3d scaled_normal(const Eigen::Vector3d& vector_area) {
  const double area = vector_area.norm();
  return area > 0 ? Eigen::Vector3d(vector_area / std::sqrt(area)) : Eigen::Vector3d::Zero();
}

// Edge vectors plus the scaled normal: the 3×(n+1) matrix every per-face fit uses.
Eigen::Matrix3Xd augmented_edges(const Topology& topology, const Positions& x, int f) {
  const int n = topology.face_size(f);
  Eigen::Matrix3Xd a(3, n + 1);
  a.leftCols(n) = face_edge_vectors(topology, x, f);
  a.col(n) = scaled_normal(face_vector_area(topology, x, f));
  return a;
}

// A face is degenerate when its augmented edges do not span 3-D robustly (zero area,
// collapsed or collinear edges): the Gram matrix's eigenvalue ratio falls below 1e-12.
bool is_degenerate(const Eigen::Matrix3d& gram) {
  if (!gram.allFinite()) return true;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(gram, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eigen.eigenvalues();
  return !(lambda(2) > 0) || lambda(0) <= 1e-12 * lambda(2);
}

void label_components(TargetData& t) {
  std::vector<char> weighted(t.face_weight.size());
  for (size_t f = 0; f < weighted.size(); ++f) weighted[f] = t.face_weight[f] != 0;
  t.num_components = connected_components(*t.topology, weighted, t.component);
  t.pinned_vertex.assign(t.num_components, -1);
  for (int v = t.topology->num_vertices() - 1; v >= 0; --v)
    t.pinned_vertex[t.component[v]] = v;  // lowest index of the component
}

// Lower triangle of K = Σ_f w_f D_fᵀ D_f, a weighted graph Laplacian over polygon edges.
Eigen::SparseMatrix<double> assemble_laplacian(const TargetData& t) {
  const Topology& topo = *t.topology;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(topo.face_vertices().size() * 3 + topo.num_vertices());
  for (int v = 0; v < topo.num_vertices(); ++v) entries.emplace_back(v, v, 0.0);  // full diagonal
  for (int f = 0; f < topo.num_faces(); ++f) {
    const double w = t.face_weight[f];
    if (w == 0) continue;
    auto fv = topo.face(f);
    const size_t n = fv.size();
    for (size_t k = 0; k < n; ++k) {
      const int a = fv[k], b = fv[(k + 1) % n];
      entries.emplace_back(a, a, w);
      entries.emplace_back(b, b, w);
      entries.emplace_back(std::max(a, b), std::min(a, b), -w);
    }
  }
  Eigen::SparseMatrix<double> K(topo.num_vertices(), topo.num_vertices());
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

// The principal submatrix K_MM of the lower-triangular K for the ascending vertex list M
// (column by column: an ascending M keeps every column's rows sorted).
Eigen::SparseMatrix<double> restrict_matrix(const Eigen::SparseMatrix<double>& K,
                                            const std::vector<int>& M) {
  std::vector<int> index(K.rows(), -1);
  for (size_t i = 0; i < M.size(); ++i) index[M[i]] = static_cast<int>(i);
  const int m = static_cast<int>(M.size());
  Eigen::SparseMatrix<double> sub(m, m);
  sub.reserve(K.nonZeros() * static_cast<Eigen::Index>(m) / std::max<Eigen::Index>(K.rows(), 1) + m);
  for (int j = 0; j < m; ++j) {
    sub.startVec(j);
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, M[j]); it; ++it)
      if (index[it.row()] >= 0) sub.insertBack(index[it.row()], j) = it.value();
  }
  sub.finalize();
  return sub;
}

// K (lower triangle) with the rows and columns of the `held` vertices replaced by the identity.
Eigen::SparseMatrix<double> identity_on(const Eigen::SparseMatrix<double>& K, const std::vector<char>& held) {
  Eigen::SparseMatrix<double> A = K;
  for (int col = 0; col < A.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
      if (held[it.row()] || held[col]) it.valueRef() = it.row() == col ? 1.0 : 0.0;
  A.prune(0.0);
  return A;
}

// K with the pinned vertex of each component held, which removes the translation null space.
Eigen::SparseMatrix<double> pin_components(const TargetData& t) {
  std::vector<char> pinned(t.laplacian.rows(), 0);
  for (int v : t.pinned_vertex) pinned[v] = 1;
  return identity_on(t.laplacian, pinned);
}

// Per-call data that depends on the source rest: per face, R_f and Q_f = P_f R_fᵀ with
// P_f = Āᵀ(ĀĀᵀ)⁻¹ the pseudo-inverse of the source rest's augmented edges, so that
// F_f = R_f Σ_k b_k q_kᵀ over the sculpt's augmented edge columns b_k.
//
// Since Ā P_f = I, w_f (F_f dX̄ − dX̄) = w_f R_f ΔB P_f R_fᵀ dX̄ with ΔB the sculpt's augmented
// edges minus the rest's, which is linear in the face's vertex displacements d (rows d_k) and
// its normal change Δν: face f adds (H_f d + h_f Δνᵀ) R_fᵀ to the right-hand side rows of its
// vertices, with H_f (n × n) and h_f (n) fixed per pair. A sculpt's work per face is that small
// product, and nothing at all where it leaves the face exactly at rest.
struct SourceFrames {
  std::vector<Eigen::Matrix3d> rotation;
  std::vector<double> q;  // rows of Q_f, 3 doubles each, face f starts at 3·(face_start[f] + f)
  std::vector<char> degenerate;
  std::vector<char> linear;  // weighted, source-valid faces: those the operator covers
  // Per face: H_f row-major, then h_f; face f starts at operator_start[f].
  std::vector<double> op;
  std::vector<int> operator_start;
  Eigen::Matrix3Xd rest_normal;  // per face: the source rest's √area·n̂
  // Source-degenerate faces in fill order, each with the faces whose mean transform it takes
  // (fill_donor: face indices while filling, then slots in donor_face + fill_face order).
  std::vector<int> fill_face, fill_start{0}, fill_donor;
  std::vector<int> donor_face;  // the source-valid faces some fill face takes F from
  int num_degenerate = 0;
};

void fill_order(const Topology& topo, const TargetData& target, SourceFrames& s) {
  std::vector<char> known(topo.num_faces());
  std::vector<int> pending;
  for (int f = 0; f < topo.num_faces(); ++f) {
    known[f] = !s.degenerate[f];
    if (s.degenerate[f] && target.face_weight[f] != 0) pending.push_back(f);
  }
  s.num_degenerate = static_cast<int>(pending.size());
  // Layer by layer: a face takes the mean of the vertex-adjacent faces known before this layer.
  while (!pending.empty()) {
    std::vector<int> next, layer;
    for (int f : pending) {
      const size_t before = s.fill_donor.size();
      for (int v : topo.face(f))
        for (int g : topo.vertex_faces(v))
          if (g != f && known[g] && target.face_weight[g] != 0) s.fill_donor.push_back(g);
      std::sort(s.fill_donor.begin() + before, s.fill_donor.end());
      s.fill_donor.erase(std::unique(s.fill_donor.begin() + before, s.fill_donor.end()),
                         s.fill_donor.end());
      if (s.fill_donor.size() == before) {
        next.push_back(f);
        continue;
      }
      s.fill_face.push_back(f);
      s.fill_start.push_back(static_cast<int>(s.fill_donor.size()));
      layer.push_back(f);
    }
    if (layer.empty()) break;  // regions with no valid face at all keep F = I
    for (int f : layer) known[f] = 1;
    pending.swap(next);
  }
}

// H_f and h_f from C = Q_f dX̄_f ((n + 1) × n): edge m = d_{m+1} − d_m contributes C(m, k) to
// edge k's change g_k, and g_k adds to vertex k + 1 and subtracts from vertex k.
void linear_operator(double weight, const Eigen::MatrixXd& C, double* out) {
  const int n = static_cast<int>(C.cols());
  auto prev = [n](int i) { return (i + n - 1) % n; };
  Eigen::MatrixXd E(n, n);  // E(k, u): weight of d_u in edge k's change
  for (int k = 0; k < n; ++k)
    for (int u = 0; u < n; ++u) E(k, u) = C(prev(u), k) - C(u, k);
  for (int v = 0; v < n; ++v) {
    for (int u = 0; u < n; ++u) out[v * n + u] = weight * (E(prev(v), u) - E(v, u));
    out[n * n + v] = weight * (C(n, prev(v)) - C(n, v));
  }
}

SourceFrames prepare_source(const TargetData& target, const Positions& source_rest,
                            TransferMethod method, int threads) {
  const Topology& topo = *target.topology;
  const auto& start = topo.face_start();
  SourceFrames s;
  s.rotation.assign(topo.num_faces(), Eigen::Matrix3d::Identity());
  s.q.assign(3 * (start.back() + topo.num_faces()), 0.0);
  s.degenerate.assign(topo.num_faces(), 0);
  s.linear.assign(topo.num_faces(), 0);
  s.rest_normal.setZero(3, topo.num_faces());
  s.operator_start.assign(topo.num_faces() + 1, 0);
  for (int f = 0; f < topo.num_faces(); ++f) {
    const int n = topo.face_size(f);
    s.operator_start[f + 1] = s.operator_start[f] + n * n + n;
  }
  s.op.assign(s.operator_start.back(), 0.0);
  parallel_for(topo.num_faces(), threads, kMinItemsPerThread, [&](int begin, int end) {
    for (int f = begin; f < end; ++f) {
      if (target.face_weight[f] == 0) continue;
      const Eigen::Matrix3Xd a = augmented_edges(topo, source_rest, f);
      const Eigen::Matrix3d gram = a * a.transpose();
      if (is_degenerate(gram)) {
        s.degenerate[f] = 1;
        continue;
      }
      const int n = topo.face_size(f);
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      if (method == TransferMethod::pixar) {
        Eigen::Matrix3Xd b(3, n + 1);
        b.leftCols(n) = target.rest_edges.middleCols(start[f], n);
        b.col(n) = target.rest_normals.col(f);
        R = closest_rotation(b * a.transpose());
      }
      s.rotation[f] = R;
      const Eigen::MatrixX3d Q = a.transpose() * gram.inverse() * R.transpose();
      double* q = s.q.data() + 3 * (start[f] + f);
      for (int k = 0; k <= n; ++k)
        for (int c = 0; c < 3; ++c) q[3 * k + c] = Q(k, c);
      linear_operator(target.face_weight[f], Q * target.rest_edges.middleCols(start[f], n),
                      s.op.data() + s.operator_start[f]);
      s.rest_normal.col(f) = a.col(n);
      s.linear[f] = 1;
    }
  });
  fill_order(topo, target, s);
  // Donors renumbered into a sculpt's transform list: source-valid donors, then the fill faces.
  std::vector<int> slot(topo.num_faces(), -1);
  for (int g : s.fill_donor)
    if (!s.degenerate[g] && slot[g] < 0) {
      slot[g] = static_cast<int>(s.donor_face.size());
      s.donor_face.push_back(g);
    }
  for (size_t i = 0; i < s.fill_face.size(); ++i)
    slot[s.fill_face[i]] = static_cast<int>(s.donor_face.size() + i);
  for (int& g : s.fill_donor) g = slot[g];
  return s;
}

// F_f of one weighted, source-valid face of a sculpt.
Eigen::Matrix3d face_transform(const TargetData& target, const SourceFrames& s, const Positions& sculpt,
                               int f) {
  const Topology& topo = *target.topology;
  auto fv = topo.face(f);
  const int n = static_cast<int>(fv.size());
  const double* q = s.q.data() + 3 * (topo.face_start()[f] + f);
  Eigen::Matrix3d fit = Eigen::Matrix3d::Zero();  // F̄_f = Σ_k b_k p_kᵀ, here already · Rᵀ
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d edge = (sculpt.row(fv[(k + 1) % n]) - sculpt.row(fv[k])).transpose();
    fit += edge * Eigen::Map<const Eigen::RowVector3d>(q + 3 * k);
  }
  fit += scaled_normal(face_vector_area(topo, sculpt, f)) * Eigen::Map<const Eigen::RowVector3d>(q + 3 * n);
  return s.rotation[f] * fit;
}

// Face f's (H_f d + h_f Δνᵀ) R_fᵀ added to its vertices' rows of r; nothing where the sculpt
// leaves the face exactly at rest (then ΔB = 0 exactly). N: the face size, or Eigen::Dynamic.
// Always inlined, so that assemble_rhs()'s x86-64-v3 clone covers it.
template <int N>
inline __attribute__((always_inline)) void add_face_rhs(const Topology& topo, const SourceFrames& s,
                                                        const Positions& source_rest,
                                                        const Positions& sculpt, int f, Positions& r) {
  auto fv = topo.face(f);
  const int n = static_cast<int>(fv.size());
  Eigen::Matrix<double, N, 3, Eigen::RowMajor> d(n, 3);
  bool moved = false;
  for (int k = 0; k < n; ++k) {
    d.row(k) = sculpt.row(fv[k]) - source_rest.row(fv[k]);
    moved |= d.row(k) != Eigen::RowVector3d::Zero();
  }
  if (!moved) return;
  const Eigen::RowVector3d normal_change =
      (scaled_normal(face_vector_area(topo, sculpt, f)) - s.rest_normal.col(f)).transpose();
  const double* op = s.op.data() + s.operator_start[f];
  const Eigen::Map<const Eigen::Matrix<double, N, N, Eigen::RowMajor>> H(op, n, n);
  const Eigen::Map<const Eigen::Matrix<double, N, 1>> h(op + n * n, n);
  const Eigen::Matrix<double, N, 3, Eigen::RowMajor> t =
      (H * d + h * normal_change) * s.rotation[f].transpose();
  for (int k = 0; k < n; ++k) r.row(fv[k]) += t.row(k);
}

// Right-hand side r of K u = Σ_f w_f D_fᵀ (F_f dX̄_f − dX̄_f)ᵀ for one sculpt (#V × 3), in
// displacement form, so a sculpt that moves nothing gives exactly zero: the per-pair operator on
// the faces it covers, then the source-degenerate faces, which take the mean F of their donors.
SK_X86_64_V3_CLONES void assemble_rhs(const TargetData& target, const SourceFrames& s,
                                      const Positions& source_rest, const Positions& sculpt,
                                      Positions& r) {
  const Topology& topo = *target.topology;
  r.setZero(topo.num_vertices(), 3);
  for (int f = 0; f < topo.num_faces(); ++f) {
    if (!s.linear[f]) continue;
    switch (topo.face_size(f)) {
      case 3: add_face_rhs<3>(topo, s, source_rest, sculpt, f, r); break;
      case 4: add_face_rhs<4>(topo, s, source_rest, sculpt, f, r); break;
      default: add_face_rhs<Eigen::Dynamic>(topo, s, source_rest, sculpt, f, r);
    }
  }
  if (s.fill_face.empty()) return;
  std::vector<Eigen::Matrix3d> F(s.donor_face.size() + s.fill_face.size());
  for (size_t i = 0; i < s.donor_face.size(); ++i) F[i] = face_transform(target, s, sculpt, s.donor_face[i]);
  const auto& start = topo.face_start();
  for (size_t i = 0; i < s.fill_face.size(); ++i) {
    Eigen::Matrix3d& Ff = F[s.donor_face.size() + i];
    Ff.setZero();
    for (int j = s.fill_start[i]; j < s.fill_start[i + 1]; ++j) Ff += F[s.fill_donor[j]];
    Ff /= double(s.fill_start[i + 1] - s.fill_start[i]);
    const int f = s.fill_face[i];
    const int n = topo.face_size(f);
    const Eigen::Matrix3Xd g = target.face_weight[f] * (Ff - Eigen::Matrix3d::Identity()) *
                               target.rest_edges.middleCols(start[f], n);
    auto fv = topo.face(f);
    for (int k = 0; k < n; ++k) {
      r.row(fv[(k + 1) % n]) += g.col(k).transpose();
      r.row(fv[k]) -= g.col(k).transpose();
    }
  }
}

// Solves the pinned K (one vertex per component held at u = 0) for every column of rhs, in place.
void solve_shared(const TargetData& target, int threads, Eigen::MatrixXd& u) {
  for (int v : target.pinned_vertex) u.row(v).setZero();
  target.factor.solve_in_place(u, threads);
}

// Vertices of each component, CSR.
struct ComponentLists {
  std::vector<int> start, vertices;
};

ComponentLists list_components(const TargetData& t) {
  ComponentLists lists;
  lists.start.assign(t.num_components + 1, 0);
  for (int c : t.component) ++lists.start[c + 1];
  std::partial_sum(lists.start.begin(), lists.start.end(), lists.start.begin());
  lists.vertices.resize(t.component.size());
  std::vector<int> at(lists.start.begin(), lists.start.end() - 1);
  for (int v = 0; v < static_cast<int>(t.component.size()); ++v)
    lists.vertices[at[t.component[v]]++] = v;
  return lists;
}

// R_c: the rotation best mapping the source rest component onto the target rest component.
std::vector<Eigen::Matrix3d> component_rotations(const TargetData& t, const ComponentLists& lists,
                                                 const Positions& source_rest, TransferMethod method) {
  std::vector<Eigen::Matrix3d> rotations(t.num_components, Eigen::Matrix3d::Identity());
  if (method != TransferMethod::pixar) return rotations;
  for (int c = 0; c < t.num_components; ++c) {
    const int begin = lists.start[c], end = lists.start[c + 1];
    Eigen::RowVector3d source_mean = Eigen::RowVector3d::Zero(), target_mean = source_mean;
    for (int i = begin; i < end; ++i) {
      source_mean += source_rest.row(lists.vertices[i]);
      target_mean += t.rest.row(lists.vertices[i]);
    }
    source_mean /= end - begin;
    target_mean /= end - begin;
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int i = begin; i < end; ++i) {
      const int v = lists.vertices[i];
      H += (t.rest.row(v) - target_mean).transpose() * (source_rest.row(v) - source_mean);
    }
    rotations[c] = closest_rotation(H);
  }
  return rotations;
}

enum class PartKind : char { untouched, anchored, free };

// How one sculpt treats each component (see the rule in transfer.h).
struct SculptPlan {
  std::vector<PartKind> kind;   // per component
  std::vector<char> is_static;  // per vertex
  std::vector<int> moved;       // held mode: the moved vertices of anchored parts, ascending
  bool hold_static = true;
  bool needs_shared_factor = false;
};

SculptPlan plan_sculpt(const TargetData& t, const ComponentLists& lists,
                       const Positions& source_rest, const Positions& sculpt, double tolerance,
                       bool hold_static) {
  SculptPlan plan;
  plan.hold_static = hold_static;
  plan.kind.assign(t.num_components, PartKind::untouched);
  plan.is_static.resize(t.component.size());
  for (int c = 0; c < t.num_components; ++c) {
    int num_static = 0;
    for (int i = lists.start[c]; i < lists.start[c + 1]; ++i) {
      const int v = lists.vertices[i];
      plan.is_static[v] = (sculpt.row(v) - source_rest.row(v)).norm() <= tolerance;
      num_static += plan.is_static[v];
    }
    const int size = lists.start[c + 1] - lists.start[c];
    plan.kind[c] = num_static == size ? PartKind::untouched
                   : num_static > 0   ? PartKind::anchored
                                      : PartKind::free;
    plan.needs_shared_factor |= plan.kind[c] == PartKind::free ||
                                (plan.kind[c] == PartKind::anchored && !hold_static);
  }
  if (hold_static)
    for (int v = 0; v < static_cast<int>(plan.is_static.size()); ++v)
      if (!plan.is_static[v] && plan.kind[t.component[v]] == PartKind::anchored) plan.moved.push_back(v);
  return plan;
}

// Solves K_MM u_M = r_M for the moved vertices M of anchored parts (static ones stay at u = 0),
// factoring K_MM once per distinct moved set.
class AnchoredSolver {
 public:
  explicit AnchoredSolver(const TargetData& target) : target_(target) {}

  // Solves sculpts `columns` (3 right-hand-side columns each, all with moved set `moved`) of rhs:
  // m × 3·columns, row k the moved vertex moved[k].
  Eigen::MatrixXd solve(const std::vector<int>& moved, const Eigen::MatrixXd& rhs,
                        std::span<const int> columns, int threads) {
    if (moved != factored_set_) refactor(moved);
    const int count = static_cast<int>(columns.size());
    const int m = static_cast<int>(moved.size());
    Eigen::MatrixXd b(m, 3 * count);
    for (int i = 0; i < count; ++i)
      for (int k = 0; k < m; ++k) b.block<1, 3>(k, 3 * i) = rhs.block<1, 3>(moved[k], columns[i]);
    factor_.solve_in_place(b, threads);
    return b;
  }

 private:
  void refactor(const std::vector<int>& moved) {
    factored_set_.clear();
    // The shared factor's ordering restricted to the moved set: no fresh AMD per set.
    const std::vector<int> ordering =
        restrict_ordering(target_.factor.ordering(), moved, target_.topology->num_vertices());
    if (!factor_.factor(restrict_matrix(target_.laplacian, moved), ordering))
      throw Error("transfer", "restricted system is not positive definite: " + factor_.failure());
    factored_set_ = moved;
  }

  const TargetData& target_;
  SparseCholesky factor_{kSimplicial};
  std::vector<int> factored_set_;
};

// The solved moved vertices of the sculpts of a block that share one moved set.
struct AnchoredGroup {
  int plan = 0;              // a sculpt of the group (its plan holds the moved set)
  std::vector<int> columns;  // first right-hand-side column of each sculpt
  Eigen::MatrixXd solution;  // AnchoredSolver::solve()

  void write(const std::vector<SculptPlan>& plans, Eigen::MatrixXd& u) const {
    const std::vector<int>& moved = plans[plan].moved;
    for (size_t i = 0; i < columns.size(); ++i)
      for (size_t k = 0; k < moved.size(); ++k)
        u.block<1, 3>(moved[k], columns[i]) = solution.block<1, 3>(k, 3 * i);
  }
};

// Held mode: solves the anchored parts of sculpts [0, plans.size()) of a block, one
// factorization per distinct moved set (sculpts with equal sets share it and one solve), the
// sets split over the solvers, one thread each.
std::vector<AnchoredGroup> solve_anchored(std::vector<AnchoredSolver>& solvers,
                                          const std::vector<SculptPlan>& plans,
                                          const Eigen::MatrixXd& rhs, int threads) {
  std::vector<int> order;
  for (int j = 0; j < static_cast<int>(plans.size()); ++j)
    if (!plans[j].moved.empty()) order.push_back(j);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return plans[a].moved < plans[b].moved; });
  std::vector<AnchoredGroup> groups;
  for (size_t first = 0; first < order.size();) {
    size_t last = first + 1;
    while (last < order.size() && plans[order[last]].moved == plans[order[first]].moved) ++last;
    AnchoredGroup group;
    group.plan = order[first];
    for (size_t i = first; i < last; ++i) group.columns.push_back(3 * order[i]);
    groups.push_back(std::move(group));
    first = last;
  }
  const int num_groups = static_cast<int>(groups.size());
  const int team = std::min(team_size(threads, num_groups, 1), static_cast<int>(solvers.size()));
  std::vector<std::exception_ptr> failure(team);
  run_team(team, [&](int t) {
    try {
      for (int g = chunk_begin(num_groups, t, team); g < chunk_begin(num_groups, t + 1, team); ++g)
        groups[g].solution = solvers[t].solve(plans[groups[g].plan].moved, rhs, groups[g].columns,
                                              team == 1 ? threads : 1);
    } catch (...) {
      failure[t] = std::current_exception();
    }
  });
  for (const auto& error : failure)
    if (error) std::rethrow_exception(error);
  return groups;
}

// Final positions from the solved displacements u: untouched parts keep the rest, anchored parts
// take u as solved (static vertices exactly at the rest) or, without holding, are shifted so
// their static vertices' mean displacement is zero; free parts get the translation rule; then
// the mask.
Positions place_components(const TargetData& t, const ComponentLists& lists, const SculptPlan& plan,
                           const std::vector<Eigen::Matrix3d>& rotations, const Positions& source_rest,
                           const Positions& sculpt, const Eigen::MatrixXd& u, int column,
                           const Eigen::VectorXd& mask) {
  Positions out = t.rest;
  for (int c = 0; c < t.num_components; ++c) {
    if (plan.kind[c] == PartKind::untouched) continue;  // target rest, bit for bit
    const int begin = lists.start[c], end = lists.start[c + 1];
    const bool held = plan.kind[c] == PartKind::anchored && plan.hold_static;
    Eigen::RowVector3d shift = Eigen::RowVector3d::Zero();
    if (plan.kind[c] == PartKind::anchored && !plan.hold_static) {
      int num_static = 0;
      for (int i = begin; i < end; ++i)
        if (plan.is_static[lists.vertices[i]]) {
          shift -= u.block<1, 3>(lists.vertices[i], column);
          ++num_static;
        }
      shift /= num_static;
    } else if (plan.kind[c] == PartKind::free) {
      Eigen::RowVector3d sum_u = shift, sum_d = shift;
      for (int i = begin; i < end; ++i) {
        const int v = lists.vertices[i];
        sum_u += u.block<1, 3>(v, column);
        sum_d += sculpt.row(v) - source_rest.row(v);
      }
      shift = ((rotations[c] * sum_d.transpose()).transpose() - sum_u) / double(end - begin);
    }
    for (int i = begin; i < end; ++i) {
      const int v = lists.vertices[i];
      if (held && plan.is_static[v]) continue;  // exactly the target rest
      Eigen::RowVector3d displacement = u.block<1, 3>(v, column) + shift;
      if (mask.size() > 0) displacement *= mask[v];
      out.row(v) = t.rest.row(v) + displacement;
    }
  }
  return out;
}

void check_rows(const Positions& x, int rows, const std::string& where, const std::string& what) {
  if (x.rows() != rows)
    throw Error(where, what + " has " + std::to_string(x.rows()) + " vertices, expected " +
                           std::to_string(rows));
  if (!x.allFinite()) throw Error(where, what + " has non-finite coordinates");
}

}  // namespace

constexpr EnumName<TransferMethod> kTransferMethods[] = {{TransferMethod::pixar, "pixar"},
                                                          {TransferMethod::sp04, "sp04"}};

TransferMethod parse_transfer_method(const std::string& name, const std::string& where) {
  return parse_enum<TransferMethod>(name, kTransferMethods, "transfer method", where);
}

const char* transfer_method_name(TransferMethod method) {
  return enum_name<TransferMethod>(method, kTransferMethods);
}

TransferTarget::TransferTarget(std::unique_ptr<detail::TransferTargetData> data) : data_(std::move(data)) {}
TransferTarget::TransferTarget(TransferTarget&&) noexcept = default;
TransferTarget& TransferTarget::operator=(TransferTarget&&) noexcept = default;
TransferTarget::~TransferTarget() = default;
const TopologyPtr& TransferTarget::topology() const { return data_->topology; }
const Positions& TransferTarget::rest() const { return data_->rest; }
int TransferTarget::num_degenerate_faces() const { return data_->num_degenerate_faces; }
int TransferTarget::num_components() const { return data_->num_components; }
const Eigen::SparseMatrix<double>& TransferTarget::laplacian() const { return data_->laplacian; }
std::span<const int> TransferTarget::pinned_vertices() const { return data_->pinned_vertex; }
long TransferTarget::factor_entries() const { return data_->factor.factor_entries(); }

TransferTarget precompute_transfer_target(TopologyPtr topology, const Positions& target_rest,
                                          const std::string& target_name) {
  if (!topology) throw Error(target_name, "no connectivity");
  check_rows(target_rest, topology->num_vertices(), target_name, "target rest");
  auto data = std::make_unique<TargetData>();
  TargetData& t = *data;
  t.topology = std::move(topology);
  t.rest = target_rest;
  const Topology& topo = *t.topology;
  const auto& start = topo.face_start();
  t.rest_edges.resize(3, start.back());
  t.rest_normals.resize(3, topo.num_faces());
  t.face_weight.assign(topo.num_faces(), 1.0);
  parallel_for(topo.num_faces(), 0, kMinItemsPerThread, [&](int begin, int end) {
    for (int f = begin; f < end; ++f) {
      const Eigen::Matrix3Xd a = augmented_edges(topo, t.rest, f);
      const int n = topo.face_size(f);
      t.rest_edges.middleCols(start[f], n) = a.leftCols(n);
      t.rest_normals.col(f) = a.col(n);
      if (is_degenerate(a * a.transpose())) t.face_weight[f] = 0.0;
    }
  });
  t.num_degenerate_faces =
      static_cast<int>(std::count(t.face_weight.begin(), t.face_weight.end(), 0.0));
  label_components(t);
  t.laplacian = assemble_laplacian(t);
  if (!t.factor.factor(pin_components(t)))
    throw Error(target_name, "transfer matrix factorization failed: " + t.factor.failure());
  return TransferTarget(std::move(data));
}

TransferResult transfer_sculpts(const TransferTarget& precompute, const Positions& source_rest,
                                std::span<const Positions* const> source_sculpts,
                                const TransferOptions& options, const TransferProgress& progress) {
  const TargetData& target = TransferTargetAccess::of(precompute);
  const int nv = target.topology->num_vertices();
  check_rows(source_rest, nv, "source", "source rest");
  for (size_t i = 0; i < source_sculpts.size(); ++i)
    check_rows(*source_sculpts[i], nv, "source", "sculpt " + std::to_string(i));
  if (options.mask.size() != 0 && options.mask.size() != nv)
    throw Error("mask", "has " + std::to_string(options.mask.size()) + " weights, expected " +
                            std::to_string(nv));
  const int threads = options.threads;
  const SourceFrames frames = prepare_source(target, source_rest, options.method, threads);
  const ComponentLists lists = list_components(target);
  const auto rotations = component_rotations(target, lists, source_rest, options.method);
  const double tolerance = options.static_tolerance * bounding_box_diagonal(source_rest);

  TransferResult result;
  result.degenerate_target_faces = target.num_degenerate_faces;
  result.degenerate_source_faces = frames.num_degenerate;
  const int total = static_cast<int>(source_sculpts.size());
  const int block = std::max(1, options.sculpts_per_solve);
  result.sculpts.reserve(total);
  Eigen::MatrixXd rhs;
  int steps_done = 0;
  auto report = [&] {
    ++steps_done;
    return !progress || progress(double(steps_done) / (2.0 * total));
  };
  std::vector<AnchoredSolver> anchored;
  for (int t = 0; t < team_size(threads, block, 1); ++t) anchored.emplace_back(target);
  for (int first = 0; first < total; first += block) {
    const int count = std::min(block, total - first);
    rhs.resize(nv, 3 * count);
    std::vector<SculptPlan> plans(count);
    const int team = team_size(threads, count, 1);
    run_team(team, [&](int t) {
      Positions r;
      for (int j = chunk_begin(count, t, team); j < chunk_begin(count, t + 1, team); ++j) {
        const Positions& sculpt = *source_sculpts[first + j];
        plans[j] = plan_sculpt(target, lists, source_rest, sculpt, tolerance, options.hold_static_vertices);
        assemble_rhs(target, frames, source_rest, sculpt, r);
        rhs.middleCols(3 * j, 3) = r;
      }
    });
    for (int j = 0; j < count; ++j)
      if (!report()) return result.cancelled = true, result;
    bool needs_shared_factor = false;
    for (const SculptPlan& plan : plans) needs_shared_factor |= plan.needs_shared_factor;
    // The anchored parts read rhs before the shared solve overwrites it with u.
    std::vector<AnchoredGroup> groups = solve_anchored(anchored, plans, rhs, threads);
    Eigen::MatrixXd& u = rhs;
    if (needs_shared_factor) solve_shared(target, threads, u);
    else u.setZero();
    for (const AnchoredGroup& group : groups) group.write(plans, u);
    const size_t placed = result.sculpts.size();
    result.sculpts.resize(placed + count);
    run_team(team, [&](int t) {
      for (int j = chunk_begin(count, t, team); j < chunk_begin(count, t + 1, team); ++j)
        result.sculpts[placed + j] = place_components(target, lists, plans[j], rotations, source_rest,
                                                      *source_sculpts[first + j], u, 3 * j, options.mask);
    });
    for (int j = 0; j < count; ++j)
      if (!report() && first + j + 1 < total) {
        result.sculpts.resize(placed + j + 1);
        return result.cancelled = true, result;
      }
  }
  return result;
}

}  // namespace sk
