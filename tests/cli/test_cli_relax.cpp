#include <gtest/gtest.h>

#include <random>

#include "core/base/atomic_file.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

struct Files {
  std::string dir, rest, noisy, out;
  Positions rest_positions, noisy_positions;
};

// A ridged sphere as REST and a noisy copy as IN, both OBJ.
Files write_inputs(const std::string& name) {
  Files f;
  f.dir = test::make_temp_dir(name);
  f.rest = f.dir + "/rest.obj";
  f.noisy = f.dir + "/noisy.obj";
  f.out = f.dir + "/out.obj";
  Mesh m = make_quad_sphere(10);
  for (int v = 0; v < m.positions.rows(); ++v)
    m.positions.row(v) *= 1.0 + 0.05 * std::sin(6 * std::atan2(m.positions(v, 1), m.positions(v, 0)));
  Document doc;
  doc.topology = m.topology;
  doc.rest = m.positions;
  save_document(doc, f.rest);
  f.rest_positions = m.positions;
  std::mt19937 rng(1);
  std::normal_distribution<double> gauss(0.0, 0.01);
  doc.rest = m.positions.unaryExpr([&](double x) { return x + gauss(rng); });
  save_document(doc, f.noisy);
  f.noisy_positions = load_document(f.noisy).rest;  // as written (text precision)
  return f;
}

std::string common(const Files& f) {
  return "relax --rest '" + f.rest + "' --mesh '" + f.noisy + "' -o '" + f.out + "'";
}

// RMS distance over the vertices within `radius` of `centre` in `where`.
double rms_in_ball(const Positions& a, const Positions& b, const Positions& where,
                   const Eigen::RowVector3d& centre, double radius) {
  double sum = 0;
  int count = 0;
  for (int v = 0; v < a.rows(); ++v)
    if ((where.row(v) - centre).norm() <= radius) sum += (a.row(v) - b.row(v)).squaredNorm(), ++count;
  return std::sqrt(sum / count);
}

TEST(CliRelax, RelaxesInsideTheSelectionOnly) {
  const Files f = write_inputs("cli-relax-basic");
  const auto r = test::run_cli(common(f) + " --select sphere:1,0,0,0.9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("relaxed"), std::string::npos);
  const Positions out = load_document(f.out).rest;
  ASSERT_EQ(out.rows(), f.rest_positions.rows());
  double before = 0, after = 0;
  int inside = 0;
  for (int v = 0; v < out.rows(); ++v) {
    const bool selected = (f.noisy_positions.row(v) - Eigen::RowVector3d(1, 0, 0)).norm() <= 0.9;
    if (!selected) {
      EXPECT_EQ(out.row(v), f.noisy_positions.row(v)) << "vertex " << v;
      continue;
    }
    ++inside;
    before += (f.noisy_positions.row(v) - f.rest_positions.row(v)).squaredNorm();
    after += (out.row(v) - f.rest_positions.row(v)).squaredNorm();
  }
  ASSERT_GT(inside, 50);
  EXPECT_LT(after, 0.5 * before);
}

TEST(CliRelax, ImplicitSolverAndOptions) {
  const Files f = write_inputs("cli-relax-implicit");
  // A cap leaves the rest of the sphere fixed, so no rigid motion of the result is free.
  const auto r = test::run_cli(common(f) + " --select sphere:1,0,0,1.2 --solver implicit --free-border");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("implicit"), std::string::npos);
  const Eigen::RowVector3d centre(1, 0, 0);
  EXPECT_LT(rms_in_ball(load_document(f.out).rest, f.rest_positions, f.noisy_positions, centre, 1.2),
            0.5 * rms_in_ball(f.noisy_positions, f.rest_positions, f.noisy_positions, centre, 1.2));
  const auto e = test::run_cli(common(f) +
                               " --select all --iterations 5 --step 0.3 --volume 0.5 --alpha 0.5");
  EXPECT_EQ(e.exit_code, 0) << e.err;
}

TEST(CliRelax, RelaxesANamedSculptOfAGltfDocument) {
  const Files f = write_inputs("cli-relax-gltf");
  Document doc;
  doc.topology = load_document(f.rest).topology;
  doc.rest = f.rest_positions;
  doc.add_sculpt("other", f.rest_positions);
  doc.add_sculpt("noisy", f.noisy_positions);
  const std::string in = f.dir + "/in.gltf", out = f.dir + "/out.gltf";
  save_document(doc, in);
  const Document written = load_document(in);
  const auto r = test::run_cli("relax --rest '" + f.rest + "' --mesh '" + in + "' -o '" + out +
                               "' --select all --sculpt noisy");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_valid_gltf(out, in);
  const Document result = load_document(out);
  ASSERT_EQ(result.sculpts.size(), 2u);
  const int noisy = result.find_sculpt("noisy"), other = result.find_sculpt("other");
  ASSERT_GE(noisy, 0);
  ASSERT_GE(other, 0);
  EXPECT_LT((result.rest - written.rest).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((result.sculpt_positions(other) - written.sculpt_positions(other)).cwiseAbs().maxCoeff(), 1e-6);
  const Positions& before = written.sculpt_positions(written.find_sculpt("noisy"));
  // Relaxing every vertex of a closed sphere leaves a free rigid motion; compare shapes through
  // the edge lengths, which relax must bring back towards the rest's.
  auto edge_error = [&](const Positions& x) {
    double sum = 0;
    for (const auto& e : doc.topology->edges()) {
      const double rest_length = (f.rest_positions.row(e[0]) - f.rest_positions.row(e[1])).norm();
      sum += std::pow((x.row(e[0]) - x.row(e[1])).norm() - rest_length, 2);
    }
    return std::sqrt(sum);
  };
  EXPECT_LT(edge_error(result.sculpt_positions(noisy)), 0.5 * edge_error(before));
}

TEST(CliRelax, UsageErrorsExitTwo) {
  const Files f = write_inputs("cli-relax-usage");
  for (const char* bad : {" --select all --solver magic", " --select all --alpha 2",
                          " --select all --iterations x", " --select all --bogus 1", ""}) {
    const auto r = test::run_cli(common(f) + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("usage"), std::string::npos);
  }
}

TEST(CliRelax, BadInputsExitOneWithOneLineNamingTheFile) {
  const Files f = write_inputs("cli-relax-errors");
  auto expect_error = [](const test::CommandResult& r, const std::string& names) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("sculptkit-cli: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  const std::string missing = f.dir + "/missing.obj";
  expect_error(test::run_cli("relax --rest '" + missing + "' --mesh '" + f.noisy + "' -o '" + f.out +
                             "' --select all"),
               missing);
  // Different connectivity.
  const std::string grid = f.dir + "/grid.obj";
  Document doc;
  Mesh g = make_quad_grid(3, 3);
  doc.topology = g.topology;
  doc.rest = g.positions;
  save_document(doc, grid);
  expect_error(test::run_cli("relax --rest '" + f.rest + "' --mesh '" + grid + "' -o '" + f.out +
                             "' --select all"),
               grid);
  expect_error(test::run_cli(common(f) + " --select all --sculpt nosuch"), "nosuch");
  expect_error(test::run_cli(common(f) + " --select sphere:1,2"), "sphere:1,2");
  // Never overwrite an input.
  const std::string before = read_file_bytes(f.noisy);
  expect_error(test::run_cli("relax --rest '" + f.rest + "' --mesh '" + f.noisy + "' -o '" + f.noisy +
                             "' --select all"),
               f.noisy);
  EXPECT_EQ(read_file_bytes(f.noisy), before);
}

}  // namespace
}  // namespace sk
