// End-to-end tests of `sculptkit-cli transfer` batches: many targets per run, the report, resuming
// with --skip-existing and a failing target in the middle, on the ICT face.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/io/io.h"
#include "core/tools/transfer/transfer.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

using test::quoted;

std::string ict(const std::string& name) { return test::ict_dir() + "/" + name + ".obj"; }

const char* const kIdentities[] = {"identity000", "identity001", "identity002"};
const char* const kSculpts[] = {"jawOpen.obj", "eyeBlink_L.obj"};

std::string obj_batch(const std::vector<std::string>& target_rests, const std::string& out_dir,
                      const std::string& extra = "") {
  std::string cmd = "transfer --source-rest " + quoted(ict("generic_neutral_mesh")) + " --sculpt " +
                    quoted(ict("jawOpen")) + " --sculpt " + quoted(ict("eyeBlink_L"));
  for (const auto& t : target_rests) cmd += " --target-rest " + quoted(t);
  return cmd + " --out-dir " + quoted(out_dir) + " " + extra;
}

std::vector<std::string> identity_rests() {
  std::vector<std::string> paths;
  for (const char* id : kIdentities) paths.push_back(ict(id));
  return paths;
}

// The value after `key` on its line of `text` (e.g. "rms: 1.5 (relative …)").
double value_after(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key << " in " << text;
  return at == std::string::npos ? -1 : std::stod(text.substr(at + key.size()));
}

TEST(CliTransferBatch, GltfBatchEqualsOneTargetAtATime) {
  const std::string dir = test::make_temp_dir("cli-transfer-batch-gltf");
  const Document neutral = load_document(ict("generic_neutral_mesh"));
  Document source;
  source.format = FileFormat::gltf;
  source.topology = neutral.topology;
  source.rest = neutral.rest;
  for (const char* name : {"jawOpen", "mouthSmile_R"}) source.add_sculpt(name, load_document(ict(name)).rest);
  save_document(source, dir + "/source.glb");
  std::string targets;
  for (const char* id : {"identity000", "identity003"}) {
    Document target = load_document(ict(id));
    target.format = FileFormat::gltf;
    save_document(target, dir + "/" + id + ".glb");
    targets += " --target " + quoted(dir + "/" + id + ".glb");
  }
  const auto batch = test::run_cli("transfer --source " + quoted(dir + "/source.glb") + targets +
                                   " --out-dir " + quoted(dir + "/batch"));
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  EXPECT_NE(batch.out.find("summary: 2 targets (0 failed, 0 skipped), 4 shapes"), std::string::npos) << batch.out;
  for (const char* id : {"identity000", "identity003"}) {
    const std::string single = dir + "/" + id + "_single.glb";
    const auto r = test::run_cli("transfer --source " + quoted(dir + "/source.glb") + " --target " +
                                 quoted(dir + "/" + id + ".glb") + " -o " + quoted(single));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    test::expect_valid_gltf(single, dir + "/" + id + ".glb");
    EXPECT_EQ(read_file_bytes(dir + "/batch/" + id + ".glb"), read_file_bytes(single)) << id;
  }
}

TEST(CliTransferBatch, ReportRowsMatchCompare) {
  const std::string dir = test::make_temp_dir("cli-transfer-batch-report");
  const auto r = test::run_cli(obj_batch({ict("identity000"), ict("identity002")}, dir + "/out",
                                         "--report " + quoted(dir + "/report.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream report(read_file_bytes(dir + "/report.csv"));
  std::string line;
  std::getline(report, line);
  EXPECT_EQ(line.rfind("target,shape,max_displacement,rms_displacement,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(report, line)) {
    std::vector<std::string> field;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) field.push_back(cell);
    ASSERT_EQ(field.size(), 9u) << line;
    const std::string output = dir + "/out/" + fs::path(field[0]).stem().string() + "/" + field[1];
    const auto c = test::run_cli("compare " + test::quoted(output) + " " + test::quoted(field[0]));
    ASSERT_EQ(c.exit_code, 0) << c.err;
    EXPECT_NEAR(std::stod(field[2]), value_after(c.out, "max: "), 1e-8 * std::stod(field[2])) << line;
    EXPECT_NEAR(std::stod(field[3]), value_after(c.out, "rms: "), 1e-8 * std::stod(field[3])) << line;
    // Held vertices: exactly at the target rest, so more than none and fewer than all.
    const int held = std::stoi(field[6]);
    EXPECT_GT(held, 0) << line;
    EXPECT_LT(held, 26719) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);  // every line after the header is a row: the summary is on stdout only
  EXPECT_NE(r.out.find("summary: 2 targets (0 failed, 0 skipped), 4 shapes"), std::string::npos) << r.out;
}

TEST(CliTransferBatch, ResumedBatchEqualsUninterruptedOne) {
  const std::string dir = test::make_temp_dir("cli-transfer-batch-resume");
  const auto full = test::run_cli(obj_batch(identity_rests(), dir + "/full"));
  ASSERT_EQ(full.exit_code, 0) << full.err;
  // Interrupted after the first target: only its outputs exist.
  const auto first = test::run_cli(obj_batch({ict("identity000"), ict("identity001")}, dir + "/resumed"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  fs::remove_all(dir + "/resumed/identity001");
  const auto kept_time = fs::last_write_time(dir + "/resumed/identity000/jawOpen.obj");
  const auto resumed = test::run_cli(obj_batch(identity_rests(), dir + "/resumed", "--skip-existing"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("3 targets (0 failed, 1 skipped)"), std::string::npos) << resumed.out;
  EXPECT_EQ(fs::last_write_time(dir + "/resumed/identity000/jawOpen.obj"), kept_time);
  for (const char* id : kIdentities)
    for (const char* sculpt : kSculpts) {
      const std::string rel = std::string("/") + id + "/" + sculpt;
      EXPECT_EQ(read_file_bytes(dir + "/resumed" + rel), read_file_bytes(dir + "/full" + rel)) << rel;
    }
}

// The CLI solves one block of sculpts_per_solve sculpts at a time (only that block's full
// positions held): more sculpts than one block give the files of one call for them all.
TEST(CliTransferBatch, MoreSculptsThanOneSolveBlockGiveTheOneCallResults) {
  const std::string dir = test::make_temp_dir("cli-transfer-batch-blocks");
  const int count = transfer_settings::sculpts_per_solve.fallback + 2;
  std::string cmd = "transfer --source-rest " + quoted(ict("generic_neutral_mesh"));
  std::vector<std::string> names;
  for (int k = 0; k < count; ++k) {
    names.push_back(std::to_string(k) + ".obj");
    fs::create_symlink(test::ict_dir() + "/" + kSculpts[k % 2], dir + "/" + names.back());
    cmd += " --sculpt " + quoted(dir + "/" + names.back());
  }
  const auto r = test::run_cli(cmd + " --target-rest " + quoted(ict("identity001")) + " --out-dir " + quoted(dir + "/out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Document source = load_document(ict("generic_neutral_mesh")), target = load_document(ict("identity001"));
  std::vector<Positions> sculpts;
  for (int k = 0; k < count; ++k) sculpts.push_back(load_document(dir + "/" + names[k]).rest);
  std::vector<const Positions*> pointers;
  for (const Positions& s : sculpts) pointers.push_back(&s);
  const TransferResult all = transfer_sculpts(precompute_transfer_target(target.topology, target.rest), source.rest, pointers);
  ASSERT_EQ(all.sculpts.size(), static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    write_obj_shape(target, all.sculpts[k], dir + "/expected_" + names[k]);
    EXPECT_EQ(read_file_bytes(dir + "/out/" + names[k]), read_file_bytes(dir + "/expected_" + names[k])) << names[k];
  }
}

TEST(CliTransferBatch, BadTargetInTheMiddleLeavesTheOthersComplete) {
  const std::string dir = test::make_temp_dir("cli-transfer-batch-bad");
  {
    std::ofstream bad(dir + "/bad.obj");
    bad << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";  // other connectivity
  }
  const auto good = test::run_cli(obj_batch({ict("identity000"), ict("identity002")}, dir + "/good"));
  ASSERT_EQ(good.exit_code, 0) << good.err;
  const auto r = test::run_cli(obj_batch({ict("identity000"), dir + "/bad.obj", ict("identity002")}, dir + "/out",
                                         "--report " + quoted(dir + "/report.json")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 targets failed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/bad"));
  for (const char* id : {"identity000", "identity002"})
    for (const char* sculpt : kSculpts) {
      const std::string rel = std::string("/") + id + "/" + sculpt;
      EXPECT_EQ(read_file_bytes(dir + "/out" + rel), read_file_bytes(dir + "/good" + rel)) << rel;
    }
  const auto report = nlohmann::json::parse(read_file_bytes(dir + "/report.json"));
  EXPECT_EQ(report["summary"]["targets"], 3);
  EXPECT_EQ(report["summary"]["failed"], 1);
  EXPECT_EQ(report["summary"]["skipped"], 0);
  EXPECT_EQ(report["summary"]["shapes"], 4);
  EXPECT_EQ(report["rows"].size(), 4u);
}

}  // namespace
}  // namespace sk
