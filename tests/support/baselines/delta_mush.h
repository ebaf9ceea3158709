// Delta-Mush / Corrective-Smooth-style baseline (Mancewicz et al. 2014; Blender's Corrective
// Smooth), written from the published description for comparisons:
// smooth the rest K times with uniform Laplacian steps, store each vertex's rest detail
// x̄_v − s̄_v in per-corner tangent frames of the smoothed rest, then smooth the input the same way
// and re-apply the detail in the smoothed input's frames, weighted by corner angle.
// Like Blender, every smoothing iteration loops over the whole mesh on one thread; the mask only
// scales each vertex's step.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"

namespace sk {

struct DeltaMushOptions {
  int iterations = 20;
  double factor = 0.5;  // λ of x_i += λ s_i (mean of neighbours − x_i)
};

// Inputs: topology, positions, per-vertex mask s (0 = fixed), options.
// Output: Jacobi uniform smoothing x_i += λ s_i (1/deg_i) Σ_j (x_j − x_i), `iterations` times.
Positions uniform_smooth(const Topology& topology, const Positions& x, const VertexWeights& mask,
                         const DeltaMushOptions& options);

class DeltaMush {
 public:
  // Inputs: topology, rest positions, mask (n weights), options. Precomputes the corner deltas.
  DeltaMush(TopologyPtr topology, const Positions& rest, const VertexWeights& mask,
            const DeltaMushOptions& options = {});
  // Inputs: current positions. Output: smoothed + rest detail; masked-out rows copied exactly.
  Positions apply(const Positions& current) const;

 private:
  TopologyPtr topology_;
  VertexWeights mask_;
  DeltaMushOptions options_;
  std::vector<Eigen::Vector3d> corner_delta_;  // per face corner, in its tangent frame
};

}  // namespace sk
