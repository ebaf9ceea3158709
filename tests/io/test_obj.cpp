#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/io/obj.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> ict_files() {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(test::ict_dir()))
    if (entry.path().extension() == ".obj") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Lines as views into `text` (no copies: the ICT round trip splits 16 files of 80k lines).
std::vector<std::string_view> split_lines(const std::string& text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.emplace_back(text.data() + start, end - start);
    start = end + 1;
  }
  return lines;
}

bool is_v_line(std::string_view line) { return line.size() > 2 && line[0] == 'v' && line[1] == ' '; }

// Expects load to fail with a message naming the file and containing `fragment`.
void expect_obj_error(const std::string& text, const std::string& fragment) {
  const std::string dir = test::make_temp_dir("obj-errors");
  test::expect_load_error_at(test::write_file(dir + "/bad.obj", text), fragment);
}

TEST(ObjRead, IctNeutralCounts) {
  Document doc = load_document(test::ict_dir() + "/generic_neutral_mesh.obj");
  EXPECT_EQ(doc.num_vertices(), 26719);
  EXPECT_EQ(doc.topology->num_faces(), 26384);
  EXPECT_EQ(doc.topology->num_quads(), 25836);
  EXPECT_EQ(doc.topology->num_triangles(), 548);
  EXPECT_EQ(doc.topology->num_ngons(), 0);
  // The README's 17 "parts" are index ranges; over polygon edges the parts split into 56 pieces
  // (teeth, eyelash strips), which an independent union-find over the f lines also finds.
  EXPECT_EQ(doc.topology->num_components(), 56);
  EXPECT_EQ(doc.format, FileFormat::obj);
  EXPECT_TRUE(doc.sculpts.empty());
  EXPECT_TRUE(doc.warnings.empty()) << doc.warnings.front();
}

// Every ICT file: writing its own positions reproduces it byte for byte; writing moved positions
// changes only the v lines, and parsing the result gives the moved positions exactly.
TEST(ObjRoundTrip, EveryIctFile) {
  const std::string dir = test::make_temp_dir("obj-ict");
  const auto files = ict_files();
  ASSERT_EQ(files.size(), 16u);
  std::shared_ptr<const Topology> first_topology;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const std::string original = read_file_bytes(file);
    Document doc = load_document(file);
    if (!first_topology) first_topology = doc.topology;
    EXPECT_TRUE(doc.topology->same_connectivity(*first_topology));

    const std::string same = dir + "/same.obj";
    write_obj_shape(doc, doc.rest, same);
    EXPECT_TRUE(read_file_bytes(same) == original);  // unchanged vertices keep their text

    Positions moved = doc.rest * (1.0 + 1e-7);
    moved.col(1).array() += 1.0 / 3.0;  // needs all 17 significant digits
    const std::string out = dir + "/moved.obj";
    write_obj_shape(doc, moved, out);
    const std::string written = read_file_bytes(out);
    const auto a = split_lines(original), b = split_lines(written);
    ASSERT_EQ(a.size(), b.size());
    int changed_v = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      if (is_v_line(a[i])) {
        ASSERT_TRUE(is_v_line(b[i])) << "line " << i + 1;
        changed_v += a[i] != b[i];
      } else {
        ASSERT_EQ(a[i], b[i]) << "line " << i + 1;
      }
    }
    EXPECT_EQ(changed_v, doc.num_vertices());
    Document reread = load_document(out);
    EXPECT_TRUE(reread.topology->same_connectivity(*doc.topology));
    EXPECT_TRUE(reread.rest == moved);  // exact, bit for bit
  }
}

TEST(ObjRead, FaceFormsNegativeIndicesAndNgons) {
  const std::string text =
      "v 0 0 0\nv 1 0 0 1.0\nv 1 1 0\nv 0 1 0\nv 2 0.5 0 0.5 0.1 0.2\r\n"
      "vt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
      "f 2//1 5//1 3//1\n"
      "f -4/1 -3/1 -1/1 -2/1 # comment\n"
      "v 3 3 0\n"
      "f 3 5 -1 4\n"
      "f 1 2 5 6 3 4\n";
  const std::string dir = test::make_temp_dir("obj-forms");
  Document doc = load_document(test::write_file(dir + "/forms.obj", text));
  ASSERT_EQ(doc.num_vertices(), 6);
  EXPECT_EQ(doc.rest(4, 0), 2.0);
  EXPECT_EQ(doc.rest(4, 1), 0.5);
  const Topology& t = *doc.topology;
  ASSERT_EQ(t.num_faces(), 5);
  auto face = [&](int f) { return std::vector<int>(t.face(f).begin(), t.face(f).end()); };
  EXPECT_EQ(face(0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(face(1), (std::vector<int>{1, 4, 2}));
  EXPECT_EQ(face(2), (std::vector<int>{1, 2, 4, 3}));
  EXPECT_EQ(face(3), (std::vector<int>{2, 4, 5, 3}));
  EXPECT_EQ(face(4), (std::vector<int>{0, 1, 4, 5, 2, 3}));
  EXPECT_EQ(t.num_ngons(), 1);

  // w, colours, CRLF and comments survive a write of moved positions.
  Positions moved = doc.rest;
  moved.array() += 0.25;
  const std::string out = dir + "/moved.obj";
  write_obj_shape(doc, moved, out);
  const std::string moved_text = read_file_bytes(out);
  const auto lines = split_lines(moved_text);
  EXPECT_EQ(lines[1], "v 1.25 0.25 0.25 1.0");
  EXPECT_EQ(lines[4], "v 2.25 0.75 0.25 0.5 0.1 0.2\r");
  EXPECT_EQ(lines[9], "f -4/1 -3/1 -1/1 -2/1 # comment");
}

// A sculpt file with its rest's faces shares the rest's topology (a sculpt set builds one, not one
// per file); one whose faces differ gets its own, and the set refuses it naming the first face.
TEST(ObjRead, SculptOfTheSameFacesSharesTheRestTopology) {
  const std::string dir = test::make_temp_dir("obj-shared");
  const std::string quads = "f 1 2 3 4\nf 2 5 6 3\n";
  const std::string points = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n";
  const std::string rest = test::write_file(dir + "/rest.obj", points + quads);
  const std::string raised =
      test::write_file(dir + "/raised.obj", "v 0 0 0\nv 1 0 0.5\nv 1 1 0.5\nv 0 1 0\nv 2 0 0\nv 2 1 0\n" + quads);
  const std::string flipped = test::write_file(dir + "/flipped.obj", points + "f 1 2 3 4\nf 2 3 6 5\n");
  const Document set = load_sculpt_set(rest, {raised});
  ASSERT_EQ(set.sculpts.size(), 1u);
  EXPECT_EQ(set.sculpt_positions(0)(1, 2), 0.5);
  const Document alone = read_obj(raised);
  const Document shared = read_obj(raised, set.topology);
  EXPECT_EQ(shared.topology, set.topology);
  EXPECT_NE(alone.topology, set.topology);
  EXPECT_TRUE(alone.topology->same_connectivity(*shared.topology));
  const Document other = read_obj(flipped, set.topology);
  EXPECT_NE(other.topology, set.topology);
  EXPECT_EQ(other.topology->num_faces(), 2);
  try {
    load_sculpt_set(rest, {flipped});
    ADD_FAILURE() << "a sculpt with other faces was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), flipped);
    EXPECT_NE(e.problem().find("first differing face 1"), std::string::npos) << e.problem();
  }
}

// read_obj_shape gives a sculpt file's positions bit for bit as the full reader does, on the
// positions-only path (comments, side data, CRLF, '+' signs, extra tokens) and on the files it
// leaves to the full reader (relative indices), and refuses what the full reader refuses with the
// full reader's message: other faces, a bad coordinate, fewer vertices.
TEST(ObjRead, ShapeFileReadsAsTheFullReaderDoes) {
  const std::string dir = test::make_temp_dir("obj-shape");
  const std::string rest = test::write_file(dir + "/rest.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
  const Document set = load_sculpt_set(rest, {});
  const std::string points = "v 0.1 0 0\r\nv +1 0 0.5 0.2 0.3 0.4\nv 1 1 1e-300 # comment\nv 0 1 0\nv 2 0 0\nv 2 1 0.3333333333333333\n";
  const std::vector<std::string> readable = {
      points + "vt 0 0\nvn 0 0 1\nusemtl skin\ng body\n# faces\nf 1/1/1 2/1/1 3/1/1 4/1/1\r\n\nf 2//1 5//1 6//1 3//1 # quad\n",
      points + "f 1 2 3 4\nf -5 -2 -1 -4\n"};  // relative indices: the full reader's path
  for (size_t k = 0; k < readable.size(); ++k) {
    const std::string path = test::write_file(dir + "/shape" + std::to_string(k) + ".obj", readable[k]);
    const Positions full = read_obj(path, set.topology).rest;
    const Positions x = read_obj_shape(path, set.topology, rest);
    ASSERT_EQ(x.rows(), full.rows()) << k;
    EXPECT_EQ(std::memcmp(x.data(), full.data(), sizeof(double) * static_cast<size_t>(x.size())), 0) << k;
  }
  const auto expect_refused = [&](const std::string& name, const std::string& text, const std::string& problem) {
    const std::string path = test::write_file(dir + "/" + name, text);
    try {
      read_obj_shape(path, set.topology, rest);
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), path);
      EXPECT_NE(e.problem().find(problem), std::string::npos) << e.problem();
    }
  };
  expect_refused("flipped.obj", points + "f 1 2 3 4\nf 2 3 6 5\n", "first differing face 1");
  expect_refused("bad.obj", "v 0 0 x\n" + points.substr(points.find('\n') + 1) + "f 1 2 3 4\nf 2 5 6 3\n",
                 "line 1: bad vertex coordinate 'x'");
  expect_refused("short.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "4 vertices / 1 faces vs 6 vertices / 2 faces");
}

// What a glTF writer takes from the faces: per corner its vt and vn (relative indices resolved),
// per face its usemtl group (names in first-use order, −1 before the first).
TEST(ObjRead, FaceSideDataForGltf) {
  const std::string dir = test::make_temp_dir("obj-side");
  const Document doc = load_document(test::write_file(
      dir + "/side.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
      "f 1 2 3\nusemtl skin\nf 1/1 2/2 3/-1\nusemtl eye\nf 1//1 3//-1 4//1\nusemtl skin\nf 2/2/1 3/3/1 4/1/1\n"));
  ASSERT_TRUE(doc.obj);
  const ObjSource& obj = *doc.obj;
  EXPECT_EQ(obj.texcoords, (std::vector<double>{0, 0, 1, 0, 1, 1}));
  EXPECT_EQ(obj.normals, (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(obj.materials, (std::vector<std::string>{"skin", "eye"}));
  EXPECT_EQ(obj.face_material, (std::vector<int>{-1, 0, 1, 0}));
  EXPECT_EQ(obj.corner_texcoord, (std::vector<int>{-1, -1, -1, 0, 1, 2, -1, -1, -1, 1, 2, 0}));
  EXPECT_EQ(obj.corner_normal, (std::vector<int>{-1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0}));
  for (const std::string& w : doc.warnings) EXPECT_EQ(w.find("(v"), std::string::npos) << w;  // no vt/vn warning

  // A vt reference past the last vt: the file still loads, without UVs, and says so.
  const Document bad = load_document(test::write_file(
      dir + "/bad_vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n"));
  EXPECT_TRUE(bad.obj->texcoords.empty());
  EXPECT_EQ(bad.obj->corner_texcoord, (std::vector<int>{-1, -1, -1}));
  ASSERT_EQ(bad.warnings.size(), 1u);
  EXPECT_NE(bad.warnings[0].find("UVs are not kept"), std::string::npos) << bad.warnings[0];
}

TEST(ObjRead, MalformedFilesNameLineAndProblem) {
  expect_obj_error("", "empty");
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
  expect_obj_error("f 1 2 3\n", "no vertices");
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: face uses vertex 4");
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 3\n", "line 4: face uses vertex index 0");
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "line 4: relative vertex index -4");
  expect_obj_error("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: vertex coordinate 'nan'");
  expect_obj_error("v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n", "not a finite number");
  expect_obj_error("v 0 0 0\nv 1 0 1e999\nv 0 1 0\nf 1 2 3\n", "line 2: bad vertex coordinate");
  expect_obj_error("v 0 0\n", "line 1: vertex needs x y z");
  expect_obj_error("v 0 0 0\nv\n", "line 2: vertex needs x y z");
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "line 4: bad face corner 'x'");
  expect_obj_error(std::string("\xFF\xFE" "v\0 \0", 6), "UTF-16");
  expect_obj_error(std::string("v 0 0 0\nv\0 1 0 0\n", 17), "line 2: NUL byte");
}

TEST(ObjRead, RepairsAndWarnings) {
  const std::string dir = test::make_temp_dir("obj-warn");
  Document doc = load_document(test::write_file(
      dir + "/warn.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf\nf 1 2\nf 1 2 3\n"));
  EXPECT_EQ(doc.topology->num_faces(), 1);
  std::string all;
  for (const auto& w : doc.warnings) all += w + "\n";
  EXPECT_NE(all.find("missing.mtl"), std::string::npos) << all;
  EXPECT_NE(all.find("skipped 2 face line(s)"), std::string::npos) << all;
  EXPECT_NE(all.find("1 vertices are used by no face"), std::string::npos) << all;

  test::write_file(dir + "/present.mtl", "newmtl a\n");
  Document ok = load_document(
      test::write_file(dir + "/ok.obj", "mtllib present.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_TRUE(ok.warnings.empty());
}

TEST(ObjWrite, RefusesToOverwriteInputAndUnknownExtensions) {
  const std::string dir = test::make_temp_dir("obj-overwrite");
  const std::string path = test::write_file(dir + "/in.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Document doc = load_document(path);
  EXPECT_THROW(write_obj_shape(doc, doc.rest, path), Error);
  EXPECT_THROW(save_document(doc, path), Error);
  EXPECT_EQ(read_file_bytes(path), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  SaveOptions allow;
  allow.allow_overwrite_input = true;
  EXPECT_NO_THROW(save_document(doc, path, allow));
  try {
    load_document(dir + "/mesh.stl");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), dir + "/mesh.stl");
  }
  EXPECT_THROW(write_obj_shape(doc, Positions::Zero(2, 3), dir + "/rows.obj"), Error);
}

TEST(ObjWrite, GeneratedDocumentWritesPlainObj) {
  Mesh grid = make_quad_grid(5, 4, 0.1);
  Document doc;
  doc.topology = grid.topology;
  doc.rest = grid.positions;
  const std::string path = test::make_temp_dir("obj-plain") + "/grid.obj";
  save_document(doc, path);
  Document reread = load_document(path);
  EXPECT_TRUE(reread.topology->same_connectivity(*doc.topology));
  EXPECT_TRUE(reread.rest == doc.rest);
}

}  // namespace
}  // namespace sk
