// Pose benchmarks: the live preview's skinning of a character (sk::skin_positions, four
// influences per vertex over a 24-joint chain, random joint rotations) at the sizes of the live
// Bandage benchmarks (bench_live.cpp, ICT face 26k/106k/422k: skinning cost depends only on the
// vertex count and influences, so a quad sphere of that size stands in). Compare the 106k run's
// time with Live/BandageStroke/106117's p50_ms: the pose must not make painting slower.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>

#include "bench/bench_meshes.h"
#include "core/rig/skin.h"

namespace {

constexpr int kJoints = 24;

struct PosedSphere {
  const sk::Mesh& mesh;
  sk::Rig rig;
  std::vector<Eigen::Matrix4d> skinning;

  explicit PosedSphere(int vertices) : mesh(sk::bench::quad_sphere_with_vertices(vertices)) {
    std::mt19937 rng(28);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int j = 0; j < kJoints; ++j) {
      rig.transforms.push_back({j, Eigen::Matrix4d::Identity()});
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
      m.topRightCorner<3, 1>() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.1;
      skinning.push_back(m);
    }
    // Four consecutive joints of the chain by height, weights of a hat function.
    rig.first.push_back(0);
    for (int v = 0; v < mesh.positions.rows(); ++v) {
      const double h = (mesh.positions(v, 1) + 1) / 2 * (kJoints - 4);
      const int j0 = std::clamp(static_cast<int>(h), 0, kJoints - 4);
      const double t = h - j0;
      const double w[4] = {(1 - t) / 3, 1.0 / 3, 1.0 / 3, t / 3};
      for (int k = 0; k < 4; ++k) {
        rig.transform.push_back(j0 + k);
        rig.weight.push_back(w[k]);
      }
      rig.first.push_back(static_cast<int>(rig.transform.size()));
    }
  }
};

void BM_Skin(benchmark::State& state) {
  const PosedSphere scene(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(sk::skin_positions(scene.rig, scene.skinning, scene.mesh.positions));
  state.counters["vertices"] = static_cast<double>(scene.mesh.positions.rows());
}

}  // namespace

BENCHMARK(BM_Skin)->Name("Pose/Skin")->Arg(26719)->Arg(106117)->Arg(422121)->Unit(benchmark::kMillisecond)->UseRealTime();
