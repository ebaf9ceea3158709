// Internal to core/tools/relax: one Jacobi sweep of explicit Relax over local rows [begin, end) of
// a region, reading positions `in` (3 per local vertex) and writing `out`. plain_sweep and
// refit_sweep load 4 doubles per vertex: `in` and `target` end with one padding entry.
#pragma once
#include <Eigen/Core>

#include "core/tools/relax/relax_region.h"

namespace sk {

struct SweepSettings {
  double alpha, step, volume;
  bool refit, first;  // re-fit R_i this sweep; first sweep (fit from the frame guess)
};

// The sweeps between rotation refits: only δ_i and the update, one pass over the CSR.
void plain_sweep(const Relaxer::Region& r, const double* in, double* __restrict out, int begin,
                 int end, const Eigen::Vector3d* target, double step);

// Refit and/or volume sweeps: edges, δ_i, C_i and the ring normal in one pass over the ring, the
// rotation Newton step(s), then the update. Returns the Newton steps taken.
int fitting_sweep(const Relaxer::Region& r, const double* in, double* __restrict out, int begin,
                  int end, const SweepSettings& o, Eigen::Matrix3d* rotation,
                  Eigen::Vector3d* target);

// Refit sweeps without volume, blocked over lanes of vertices so the rotation Newton steps
// vectorise. Returns the Newton steps taken.
int refit_sweep(const Relaxer::Region& r, const double* in, double* __restrict out, int begin,
                int end, double alpha, double step, bool first, Eigen::Matrix3d* rotation,
                Eigen::Vector3d* target);

}  // namespace sk
