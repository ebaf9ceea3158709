// The precompute reuse rule (core/tools/solver_cache.h): a solver is kept when only solve-side
// settings or the selection change, and rebuilt when the energy or the input changes; the kept
// Bandage solver then follows a changed free set by updating or refactoring its factor.
#include "core/tools/solver_cache.h"

#include <gtest/gtest.h>

#include "core/mesh/primitives.h"
#include "core/tools/bandage/bandage.h"
#include "core/tools/relax/relax.h"
#include "tests/support/test_meshes.h"

namespace sk {
namespace {

TEST(SolverCache, OnlyPrecomputeSettingsDecide) {
  BandageOptions built;
  BandageOptions wanted = built;
  wanted.keep_volume = !built.keep_volume;  // solve-side
  EXPECT_TRUE(precompute_serves(kBandageSettings, setting_values(built), setting_values(wanted)));
  wanted = built;
  wanted.power = 3;
  EXPECT_FALSE(precompute_serves(kBandageSettings, setting_values(built), setting_values(wanted)));
  wanted = built;
  wanted.laplacian = LaplacianKind::uniform;
  EXPECT_FALSE(precompute_serves(kBandageSettings, setting_values(built), setting_values(wanted)));
  // Values that are not one per setting never match (a stale or foreign key).
  EXPECT_FALSE(precompute_serves(kBandageSettings, setting_values(built), std::vector<double>{2}));
}

TEST(SolverCache, BandageKeepsItsFactorUntilTheEnergyChanges) {
  const Mesh sphere = make_quad_sphere(6);
  SolverCache<BandageSolver> cache(kBandageSettings);
  int built = 0;
  auto solver_for = [&](const BandageOptions& options) -> BandageSolver& {
    return cache.get(sphere.topology.get(), setting_values(options), [&] {
      ++built;
      return std::make_unique<BandageSolver>(sphere.topology, sphere.positions, options);
    });
  };
  const VertexWeights cap = test::ball_selection(sphere.positions, {0, 0, 1}, 0.6);
  const VertexWeights wider = test::ball_selection(sphere.positions, {0, 0, 1}, 0.7);
  const Positions shape = test::jitter(sphere.positions, 0.05, 3);
  BandageOptions options;
  BandageStats stats;
  BandageSolver* first = &solver_for(options);
  first->solve(shape, cap, &stats);
  EXPECT_EQ(stats.update, DirichletUpdate::refactor);

  // Solve-side only: the same solver, and the same free set costs a back-substitution.
  options.keep_volume = true;
  BandageSolver& kept = solver_for(options);
  EXPECT_TRUE(cache.reused());
  EXPECT_EQ(&kept, first);
  kept.set_keep_volume(options.keep_volume);
  kept.solve(test::jitter(sphere.positions, 0.05, 4), cap, &stats);
  EXPECT_EQ(stats.update, DirichletUpdate::solve_only);
  // The free set changed: the kept solver's factor follows it (rows added or a new region).
  kept.solve(shape, wider, &stats);
  EXPECT_NE(stats.update, DirichletUpdate::solve_only);
  EXPECT_GT(stats.added, 0);
  EXPECT_EQ(built, 1);

  // The energy changed: a new solver, which factors afresh.
  options.power = 3;
  BandageSolver& rebuilt = solver_for(options);
  EXPECT_FALSE(cache.reused());
  EXPECT_EQ(built, 2);
  rebuilt.solve(shape, cap, &stats);
  EXPECT_EQ(stats.update, DirichletUpdate::refactor);
  EXPECT_EQ(rebuilt.options().power, 3);
}

TEST(SolverCache, AnotherInputIsANewSolver) {
  const Mesh a = make_quad_sphere(3), b = make_quad_sphere(3);
  SolverCache<Relaxer> cache({});  // Relax's rest weights depend on no setting
  int built = 0;
  auto relaxer_for = [&](const Mesh& mesh) -> Relaxer& {
    return cache.get(mesh.topology.get(), {}, [&] {
      ++built;
      return std::make_unique<Relaxer>(mesh.topology, mesh.positions);
    });
  };
  Relaxer* first = &relaxer_for(a);
  EXPECT_EQ(&relaxer_for(a), first);
  EXPECT_TRUE(cache.reused());
  relaxer_for(b);
  EXPECT_FALSE(cache.reused());
  EXPECT_EQ(built, 2);
}

}  // namespace
}  // namespace sk
