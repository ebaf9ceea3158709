#include "core/io/recovery.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <string_view>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

bool same_bits(const Positions& a, const Positions& b) {
  return a.rows() == b.rows() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

// Quads, a triangle and a pentagon; awkward doubles; three sculpts (sparse, dense, unchanged).
struct Sample {
  Document doc;
  VertexWeights selection;
  int active = 1;
};

Sample make_sample() {
  Mesh grid = make_quad_grid(3, 2);  // 12 vertices, 6 quads
  std::vector<std::vector<int>> faces = test::faces_of(*grid.topology);
  faces.push_back({3, 12, 7});
  faces.push_back({11, 13, 14, 15, 16});
  Sample s;
  s.doc.path = "/studio/chars/hero_v3.glb";
  s.doc.format = FileFormat::glb;
  s.doc.topology = std::make_shared<Topology>(17, faces);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  s.doc.rest = Positions::NullaryExpr(17, 3, [&](Eigen::Index, Eigen::Index) { return u(rng); });
  s.doc.rest(0, 0) = -0.0;
  s.doc.rest(1, 1) = std::numeric_limits<double>::denorm_min();
  s.doc.rest(2, 2) = 1e300;
  s.doc.rest(3, 0) = 0.1;  // not representable exactly in decimal round trips
  Positions sparse = s.doc.rest;
  sparse(4, 1) += 1e-13;
  sparse(16, 2) = -7.25;
  s.doc.add_sculpt("jawOpen", sparse);
  s.doc.add_sculpt("smile_L \xc3\xbc", s.doc.rest * 1.5);
  s.doc.add_sculpt("", s.doc.rest);
  s.selection = VertexWeights::Zero(17);
  s.selection[0] = 1;
  s.selection[5] = 0.3;
  s.selection[16] = std::numeric_limits<double>::min();
  return s;
}

void expect_same(const RecoveryState& r, const Sample& s) {
  EXPECT_EQ(r.document.path, s.doc.path);
  EXPECT_EQ(r.document.format, s.doc.format);
  ASSERT_TRUE(r.document.topology);
  EXPECT_TRUE(r.document.topology->same_connectivity(*s.doc.topology));
  EXPECT_TRUE(same_bits(r.document.rest, s.doc.rest));
  ASSERT_EQ(r.document.sculpts.size(), s.doc.sculpts.size());
  for (size_t i = 0; i < s.doc.sculpts.size(); ++i) {
    EXPECT_EQ(r.document.sculpts[i].name, s.doc.sculpts[i].name);
    EXPECT_TRUE(same_bits(r.document.sculpt_positions(i), s.doc.sculpt_positions(i))) << i;
  }
  EXPECT_EQ(r.selection, s.selection);
  EXPECT_EQ(r.active_sculpt, s.active);
}

TEST(Recovery, RoundTripIsExact) {
  const Sample s = make_sample();
  const std::string path = test::make_temp_dir("recovery-roundtrip") + "/autosave.skr";
  write_recovery(path, s.doc, s.selection, s.active);
  expect_same(read_recovery(path), s);
  // Sign of zero survives (the file stores bits, not decimal text).
  EXPECT_TRUE(std::signbit(read_recovery(path).document.rest(0, 0)));
}

TEST(Recovery, RoundTripOfTheIctFaceWithSculpts) {
  Sample s;
  s.doc = load_document(test::ict_dir() + "/generic_neutral_mesh.obj");
  for (const char* name : {"jawOpen", "eyeBlink_L"})
    s.doc.add_sculpt(name, load_document(test::ict_dir() + "/" + name + ".obj").rest);
  s.selection = VertexWeights::Zero(s.doc.num_vertices());
  s.selection.segment(1000, 500).setConstant(0.75);
  s.active = 0;
  const std::string path = test::make_temp_dir("recovery-ict") + "/ict.skr";
  write_recovery(path, s.doc, s.selection, s.active);
  expect_same(read_recovery(path), s);
  // Smaller than the polygons plus three full shapes: only moved vertices are stored.
  const size_t polygons = 4 * (s.doc.topology->num_faces() + s.doc.topology->face_vertices().size());
  const size_t shapes = 3 * s.doc.num_vertices() * 3 * sizeof(double);
  EXPECT_LT(std::filesystem::file_size(path), polygons + shapes);
}

TEST(Recovery, SculptsCostOnlyTheirMovedVertices) {
  Sample s = make_sample();
  const size_t with = encode_recovery(s.doc, s.selection, s.active, "m").size();
  s.doc.sculpts.erase(s.doc.sculpts.begin());  // the sculpt moving 2 vertices
  const size_t without = encode_recovery(s.doc, s.selection, 0, "m").size();
  EXPECT_EQ(with - without, 12 + 4 + 7 + 4 + 2 * (4 + 24));  // header, name, count, 2 vertices
}

TEST(Recovery, EmptySelectionReadsAsAllZeroAndRestIsActive) {
  Sample s = make_sample();
  const std::string bytes = encode_recovery(s.doc, VertexWeights(), -1, "memory");
  const RecoveryState r = decode_recovery(bytes, "memory");
  EXPECT_EQ(r.selection, VertexWeights::Zero(17));
  EXPECT_EQ(r.active_sculpt, -1);
}

TEST(Recovery, EveryTruncationIsAnErrorNamingTheFile) {
  const Sample s = make_sample();
  const std::string bytes = encode_recovery(s.doc, s.selection, s.active, "memory");
  ASSERT_GT(bytes.size(), 500u);
  for (size_t length = 0; length < bytes.size(); ++length) {
    try {
      decode_recovery(bytes.substr(0, length), "autosave.skr");
      ADD_FAILURE() << "length " << length << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), "autosave.skr");
      EXPECT_NE(e.problem().find("truncated"), std::string::npos) << length << ": " << e.what();
    }
  }
  // Through real files too (including an empty one).
  const std::string dir = test::make_temp_dir("recovery-truncated");
  for (size_t length : {size_t{0}, size_t{5}, size_t{13}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string path = dir + "/cut" + std::to_string(length) + ".skr";
    write_file_atomic(path, bytes.substr(0, length));
    try {
      read_recovery(path);
      ADD_FAILURE() << "length " << length << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), path);
    }
  }
  EXPECT_THROW(read_recovery(dir + "/missing.skr"), Error);
}

TEST(Recovery, EverySingleByteCorruptionIsAnError) {
  const Sample s = make_sample();
  const std::string bytes = encode_recovery(s.doc, s.selection, s.active, "memory");
  for (size_t at = 0; at < bytes.size(); ++at)
    for (unsigned char flip : {0x01, 0x80, 0xff}) {
      std::string bad = bytes;
      bad[at] = static_cast<char>(bad[at] ^ flip);
      EXPECT_THROW(decode_recovery(bad, "x.skr"), Error) << "byte " << at << " ^ " << int(flip);
    }
  EXPECT_THROW(decode_recovery(bytes + "tail", "x.skr"), Error);
  EXPECT_THROW(decode_recovery("P3\n2 2\n255\n", "x.skr"), Error);  // another file type
}

// Crafted files with a valid checksum: the content checks must catch them on their own.
// Resealed as version 1 files, which the reader still takes: bytewise FNV-1a 64, written again
// here; the END chunk is the file's last 20 bytes.
void reseal(std::string& bytes) {
  bytes[8] = 1;
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (size_t i = 0; i + 20 < bytes.size(); ++i)
    hash = (hash ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ull;
  std::memcpy(&bytes[bytes.size() - 8], &hash, 8);
}

// Version 2's checksum, written again here: FNV-1a over 8-byte little-endian words, the last one
// zero-padded, then the byte count.
std::uint64_t word_checksum(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < bytes.size(); i += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, bytes.data() + i, std::min<size_t>(8, bytes.size() - i));
    hash = (hash ^ word) * 0x100000001b3ull;
  }
  return (hash ^ bytes.size()) * 0x100000001b3ull;
}

TEST(Recovery, FilesAreVersionTwoAndVersionOneFilesAreStillRead) {
  const Sample s = make_sample();
  std::string bytes = encode_recovery(s.doc, s.selection, s.active, "memory");
  ASSERT_EQ(bytes[8], 2);
  std::uint64_t stored;
  std::memcpy(&stored, &bytes[bytes.size() - 8], 8);
  EXPECT_EQ(stored, word_checksum(std::string_view(bytes).substr(0, bytes.size() - 20)));
  const RecoveryState current = decode_recovery(bytes, "v2.skr");
  reseal(bytes);
  const RecoveryState old = decode_recovery(bytes, "v1.skr");
  EXPECT_TRUE(old.document.rest == current.document.rest);
  ASSERT_EQ(old.document.sculpts.size(), current.document.sculpts.size());
  for (size_t k = 0; k < old.document.sculpts.size(); ++k)
    EXPECT_TRUE(old.document.sculpt_positions(k) == current.document.sculpt_positions(k));
  bytes[bytes.size() - 8] ^= 1;
  EXPECT_THROW(decode_recovery(bytes, "v1.skr"), Error);
}

// Payload offset of the first chunk with this tag.
size_t payload_of(const std::string& bytes, const std::string& tag) {
  size_t at = 12;
  while (at + 12 <= bytes.size()) {
    std::uint64_t size;
    std::memcpy(&size, &bytes[at + 4], 8);
    if (bytes.compare(at, 4, tag) == 0) return at + 12;
    at += 12 + size;
  }
  ADD_FAILURE() << "no chunk " << tag;
  return 0;
}

template <class T>
std::string patched(std::string bytes, const std::string& tag, size_t offset, T value) {
  std::memcpy(&bytes[payload_of(bytes, tag) + offset], &value, sizeof value);
  reseal(bytes);
  return bytes;
}

TEST(Recovery, ContentChecksCatchCraftedFiles) {
  const Sample s = make_sample();
  const std::string good = encode_recovery(s.doc, s.selection, s.active, "memory");
  EXPECT_NO_THROW(decode_recovery(patched(good, "ACTV", 0, std::int32_t{2}), "c.skr"));
  const std::map<std::string, std::string> crafted = {
      {"active sculpt 3 of 3", patched(good, "ACTV", 0, std::int32_t{3})},
      {"active sculpt -2", patched(good, "ACTV", 0, std::int32_t{-2})},
      {"format 7", patched(good, "FRMT", 0, std::uint8_t{7})},
      {"vertex count too large", patched(good, "TOPO", 0, std::uint32_t{0x7fffffff})},
      {"face count too large", patched(good, "TOPO", 4, std::uint32_t{0xffffffff})},
      {"face of 2 vertices", patched(good, "TOPO", 8, std::uint32_t{2})},
      {"face size too large", patched(good, "TOPO", 8, std::uint32_t{0xfffffff0})},
      {"face index out of range", patched(good, "TOPO", 8 + 4 * 8, std::uint32_t{17})},
      {"rest NaN", patched(good, "REST", 8, std::nan(""))},
      {"rest infinity", patched(good, "REST", 0, std::numeric_limits<double>::infinity())},
      {"sculpt name too long", patched(good, "SCLP", 0, std::uint32_t{1000})},
      {"sculpt moved count too large", patched(good, "SCLP", 4 + 7, std::uint32_t{0x10000000})},
      {"sculpt index out of range", patched(good, "SCLP", 4 + 7 + 4, std::uint32_t{99})},
      {"sculpt indices descending", patched(good, "SCLP", 4 + 7 + 4, std::uint32_t{16})},
      {"selection count too large", patched(good, "SELW", 0, std::uint32_t{4})},
      {"selection weight 2", patched(good, "SELW", 4 + 3 * 4, 2.0)},
      {"selection weight -1", patched(good, "SELW", 4 + 3 * 4 + 8, -1.0)},
      {"selection indices not ascending", patched(good, "SELW", 4, std::uint32_t{5})},
      {"version 3", [&] {
         std::string b = good;
         b[8] = 3;
         return b;
       }()},
  };
  for (const auto& [what, bytes] : crafted) {
    try {
      decode_recovery(bytes, "c.skr");
      ADD_FAILURE() << what << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), "c.skr") << what;
    }
  }
}

// Two parts of the sample: a grid (carrying jawOpen) and the rest of its vertices on a cap
// mesh with two instances; the cap hidden, the grid locked.
RecoveryParts sample_parts() {
  RecoveryParts p;
  p.parts = {{"GridNode", "grid", 0, 12, {"jawOpen"}},
             {"CapL", "cap \xc3\xbc", 12, 3, {}},
             {"CapR", "cap \xc3\xbc", 15, 2, {}}};
  p.hidden = {false, true, false};
  p.locked = {true, false, false};
  return p;
}

TEST(Recovery, PartsWithTheirHiddenAndLockedStateRoundTrip) {
  const Sample s = make_sample();
  const RecoveryParts parts = sample_parts();
  const std::string path = test::make_temp_dir("recovery-parts") + "/parts.skr";
  write_recovery(path, s.doc, s.selection, s.active, parts);
  const RecoveryState r = read_recovery(path);
  expect_same(r, s);
  ASSERT_EQ(r.parts.parts.size(), 3u);
  for (size_t p = 0; p < 3; ++p) {
    EXPECT_EQ(r.parts.parts[p].node, parts.parts[p].node);
    EXPECT_EQ(r.parts.parts[p].mesh, parts.parts[p].mesh);
    EXPECT_EQ(r.parts.parts[p].first_vertex, parts.parts[p].first_vertex);
    EXPECT_EQ(r.parts.parts[p].vertex_count, parts.parts[p].vertex_count);
    EXPECT_EQ(r.parts.parts[p].sculpts, parts.parts[p].sculpts);
  }
  EXPECT_EQ(r.parts.hidden, parts.hidden);
  EXPECT_EQ(r.parts.locked, parts.locked);
}

TEST(Recovery, FilesWithoutPartsReadWithNone) {
  // Files written before parts were stored end with ACTV: they are still read, with no parts.
  const Sample s = make_sample();
  const std::string bytes = encode_recovery(s.doc, s.selection, s.active, "old.skr");
  EXPECT_EQ(bytes.find("PART"), std::string::npos);
  const RecoveryState r = decode_recovery(bytes, "old.skr");
  expect_same(r, s);
  EXPECT_TRUE(r.parts.parts.empty() && r.parts.hidden.empty() && r.parts.locked.empty());
}

TEST(Recovery, CraftedPartsAreRefused) {
  const Sample s = make_sample();
  const std::string good = encode_recovery(s.doc, s.selection, s.active, "memory", sample_parts());
  const size_t first = 4 + 8 + 4 + 4;  // after "GridNode" and "grid"
  const std::map<std::string, std::string> crafted = {
      {"part node name too long", patched(good, "PART", 0, std::uint32_t{1000})},
      {"part starts past the mesh", patched(good, "PART", first, std::uint32_t{18})},
      {"part runs past the mesh", patched(good, "PART", first + 4, std::uint32_t{0xfffffff0})},
      {"part flags 4", patched(good, "PART", first + 8, std::uint8_t{4})},
      {"part sculpt count too large", patched(good, "PART", first + 9, std::uint32_t{3})},
  };
  for (const auto& [what, bytes] : crafted) {
    try {
      decode_recovery(bytes, "c.skr");
      ADD_FAILURE() << what << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where(), "c.skr") << what;
    }
  }
  RecoveryParts outside = sample_parts();
  outside.parts[2].vertex_count = 3;  // 15 + 3 > 17 vertices
  EXPECT_THROW(encode_recovery(s.doc, s.selection, s.active, "m", outside), Error);
  RecoveryParts unflagged = sample_parts();
  unflagged.locked.pop_back();
  EXPECT_THROW(encode_recovery(s.doc, s.selection, s.active, "m", unflagged), Error);
}

TEST(Recovery, InconsistentInputIsRefusedAndTheOldFileKept) {
  const Sample s = make_sample();
  const std::string path = test::make_temp_dir("recovery-refused") + "/autosave.skr";
  write_recovery(path, s.doc, s.selection, s.active);
  Sample bad = make_sample();
  bad.doc.sculpts[1].shape = SculptShape(bad.doc.rest.topRows(10), bad.doc.sculpt_positions(1).topRows(10));
  EXPECT_THROW(write_recovery(path, bad.doc, s.selection, s.active), Error);
  EXPECT_THROW(write_recovery(path, s.doc, VertexWeights::Zero(3), s.active), Error);
  EXPECT_THROW(write_recovery(path, s.doc, VertexWeights::Constant(17, 1.5), s.active), Error);
  EXPECT_THROW(write_recovery(path, s.doc, s.selection, 3), Error);
  EXPECT_THROW(write_recovery(path, s.doc, s.selection, -2), Error);
  Sample nan = make_sample();
  nan.doc.rest(3, 1) = std::nan("");
  EXPECT_THROW(write_recovery(path, nan.doc, s.selection, s.active), Error);
  try {
    write_recovery(path, bad.doc, s.selection, s.active);
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), path);
  }
  expect_same(read_recovery(path), s);
  EXPECT_THROW(write_recovery("/nonexistent-folder/x.skr", s.doc, s.selection, s.active), Error);
}

}  // namespace
}  // namespace sk
