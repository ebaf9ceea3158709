#include "autosave.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "atomic_file.h"
#include "error.h"

namespace sk::ui {

namespace {

// Format: magic line, then little-endian int64 / double / length-prefixed strings.
constexpr char kMagic[] = "sculptkit-recovery 1\n";

class Writer {
 public:
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    i64(static_cast<std::int64_t>(s.size()));
    bytes_ += s;
  }
  void doubles(const double* p, std::size_t n) { raw(p, n * sizeof(double)); }
  std::string bytes_;

 private:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}
  std::int64_t i64() {
    std::int64_t v;
    raw(&v, sizeof v);
    return v;
  }
  double f64() {
    double v;
    raw(&v, sizeof v);
    return v;
  }
  std::int64_t count(std::int64_t limit) {
    const std::int64_t n = i64();
    if (n < 0 || n > limit) throw Error(where_, "corrupt recovery file (bad count)");
    return n;
  }
  std::string str() {
    const auto n = static_cast<std::size_t>(count(static_cast<std::int64_t>(bytes_.size())));
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void doubles(double* p, std::size_t n) { raw(p, n * sizeof(double)); }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  void skip(std::size_t n) { need(n); pos_ += n; }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - pos_ < n) throw Error(where_, "recovery file is truncated");
  }
  void raw(void* p, std::size_t n) {
    need(n);
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  const std::string& bytes_;
  std::string where_;
  std::size_t pos_ = 0;
};

}  // namespace

void write_recovery_file(const std::string& path, const Document& doc,
                         const VertexWeights& selection, int active_sculpt) {
  Writer w;
  w.bytes_ = kMagic;
  w.str(doc.path);
  w.i64(doc.num_vertices());
  const Topology& t = *doc.topology;
  w.i64(t.num_faces());
  for (int f = 0; f <= t.num_faces(); ++f) w.i64(t.face_start()[f]);
  for (int v : t.face_vertices()) w.i64(v);
  w.doubles(doc.rest.data(), static_cast<std::size_t>(doc.rest.size()));
  w.i64(static_cast<std::int64_t>(doc.sculpts.size()));
  for (const Sculpt& s : doc.sculpts) {
    w.str(s.name);
    w.doubles(s.positions.data(), static_cast<std::size_t>(s.positions.size()));
  }
  w.i64(active_sculpt);
  const bool has_selection = selection.size() == doc.num_vertices();
  w.i64(has_selection ? 1 : 0);
  if (has_selection) w.doubles(selection.data(), static_cast<std::size_t>(selection.size()));
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  write_file_atomic(path, w.bytes_);
}

RecoveredSession read_recovery_file(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  if (bytes.compare(0, sizeof kMagic - 1, kMagic) != 0)
    throw Error(path, "not a sculptkit recovery file");
  Reader r(bytes, path);
  r.skip(sizeof kMagic - 1);
  RecoveredSession out;
  Document& doc = out.document;
  doc.path = r.str();
  const auto limit = static_cast<std::int64_t>(bytes.size() / 8);
  const int n = static_cast<int>(r.count(limit));
  const int num_faces = static_cast<int>(r.count(limit));
  std::vector<std::int64_t> start(num_faces + 1);
  for (auto& s : start) s = r.count(limit);
  std::vector<std::vector<int>> faces(num_faces);
  for (int f = 0; f < num_faces; ++f) {
    if (start[f + 1] < start[f]) throw Error(path, "corrupt recovery file (face table)");
    for (std::int64_t k = start[f]; k < start[f + 1]; ++k) faces[f].push_back(static_cast<int>(r.count(n - 1)));
  }
  doc.topology = std::make_shared<Topology>(n, faces, path);
  doc.rest.resize(n, 3);
  r.doubles(doc.rest.data(), static_cast<std::size_t>(doc.rest.size()));
  const auto num_sculpts = r.count(limit);
  for (std::int64_t k = 0; k < num_sculpts; ++k) {
    Sculpt s;
    s.name = r.str();
    s.positions.resize(n, 3);
    r.doubles(s.positions.data(), static_cast<std::size_t>(s.positions.size()));
    doc.sculpts.push_back(std::move(s));
  }
  out.active_sculpt = static_cast<int>(r.i64());
  if (out.active_sculpt < -1 || out.active_sculpt >= static_cast<int>(num_sculpts))
    throw Error(path, "corrupt recovery file (active sculpt)");
  if (r.i64() == 1) {
    out.selection.resize(n);
    r.doubles(out.selection.data(), static_cast<std::size_t>(n));
  } else {
    out.selection = VertexWeights::Zero(n);
  }
  if (r.remaining() != 0) throw Error(path, "corrupt recovery file (trailing bytes)");
  return out;
}

std::string default_recovery_path() {
  std::string base;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) base = std::string(xdg);
  else if (const char* home = std::getenv("HOME"); home && *home) base = std::string(home) + "/.local/state";
  else base = "/tmp";
  return base + "/sculptkit/recovery.skr";
}

}  // namespace sk::ui
