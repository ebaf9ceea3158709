#include "core/io/usd_bridge.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/gltf/gltf.h"

#ifndef SK_USD_PYTHON
#define SK_USD_PYTHON "python3"
#endif
#ifndef SK_USD_HELPER
#define SK_USD_HELPER "usd_helper.py"
#endif

extern char** environ;

namespace sk {
namespace {

constexpr char kMagic[] = "SKUSD001";

// A temporary file removed when it goes out of scope.
class TempFile {
 public:
  TempFile() {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/sculptkit-usd-XXXXXX";
    const int fd = mkstemp(path_.data());
    if (fd < 0) throw Error(path_, "cannot create a temporary file for the USD helper");
    close(fd);
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string env_or(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

// Runs `python usd_helper.py args…` (SK_PYTHON / SK_USD_HELPER override the built-in paths) and
// returns its stdout; throws sk::Error(where, helper's line) when it exits non-zero.
std::string run_helper(const std::vector<std::string>& args, const std::string& where) {
  // -B: no __pycache__ beside the script (it runs from the source tree).
  std::vector<std::string> argv = {env_or("SK_PYTHON", SK_USD_PYTHON), "-B",
                                   env_or("SK_USD_HELPER", SK_USD_HELPER)};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  int out[2];
  if (pipe(out) != 0) throw Error(where, "cannot start the USD helper (pipe)");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addclose(&actions, out[1]);
  // pxr's diagnostics (Tf warnings) would add lines: the helper's one line on stdout says it all.
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, cargv[0], &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    close(out[0]);
    close(out[1]);
    throw Error(where, "cannot run " + argv[0] + ": " + std::strerror(spawned));
  }
  close(out[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) != 0;)
    if (n > 0) text.append(buffer, static_cast<size_t>(n));
    else if (errno != EINTR) break;
  close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return text;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (const size_t cut = text.rfind('\n'); cut != std::string::npos) text = text.substr(cut + 1);
  if (text.empty()) throw Error(where, "the USD helper failed (is usd-core installed? scripts/install-deps.sh)");
  if (text.rfind(where + ": ", 0) == 0) throw Error(where, text.substr(where.size() + 2));
  throw Error("", text);  // the line names another file (an input of a write)
}

class PayloadReader {
 public:
  PayloadReader(std::string bytes, std::string where) : bytes_(std::move(bytes)), where_(std::move(where)) {
    if (bytes_.compare(0, 8, kMagic) != 0) throw Error(where_, "bad payload from the USD helper");
    at_ = 8;
  }
  uint32_t u32() {
    uint32_t v;
    take(&v, 4);
    return v;
  }
  std::string text() {
    std::string s(count(1), '\0');
    take(s.data(), s.size());
    return s;
  }
  std::vector<int> ints() {
    std::vector<int> v(count(sizeof(int)));
    take(v.data(), v.size() * sizeof(int));
    return v;
  }
  Positions positions() {
    Positions p(count(3 * sizeof(double)), 3);
    take(p.data(), static_cast<size_t>(p.size()) * sizeof(double));
    return p;
  }

 private:
  // A row count, checked against what is left before anything is allocated for it.
  Eigen::Index count(size_t row_bytes) {
    const uint32_t n = u32();
    if (n * row_bytes > bytes_.size() - at_) throw Error(where_, "truncated payload from the USD helper");
    return static_cast<Eigen::Index>(n);
  }
  void take(void* to, size_t n) {
    if (n > bytes_.size() - at_) throw Error(where_, "truncated payload from the USD helper");
    if (n > 0) std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string bytes_, where_;
  size_t at_ = 0;
};

class PayloadWriter {
 public:
  PayloadWriter() { bytes_.append(kMagic, 8); }
  void u32(size_t v) {
    const auto x = static_cast<uint32_t>(v);
    bytes_.append(reinterpret_cast<const char*>(&x), 4);
  }
  void text(const std::string& s) {
    u32(s.size());
    bytes_ += s;
  }
  void ints(const std::vector<int>& v) {
    u32(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(int));
  }
  void positions(const Positions& p) {
    u32(static_cast<size_t>(p.rows()));
    if (p.size() > 0) bytes_.append(reinterpret_cast<const char*>(p.data()), static_cast<size_t>(p.size()) * sizeof(double));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Faces of every part, offset to document vertices, and the parts' infos.
Document document_from_payload(const std::string& path, PayloadReader& in) {
  auto source = std::make_shared<UsdSource>();
  std::vector<std::vector<int>> faces;
  const uint32_t num_parts = in.u32();
  int first = 0;
  for (uint32_t k = 0; k < num_parts; ++k) {
    UsdPartInfo part;
    part.prim = in.text();
    part.instanced = in.u32() != 0;
    part.vertex_count = static_cast<int>(in.u32());
    part.first_vertex = first;
    const std::vector<int> counts = in.ints(), indices = in.ints();
    size_t corner = 0;
    for (const int count : counts) {
      std::vector<int>& face = faces.emplace_back();
      for (int i = 0; i < count; ++i) face.push_back(first + indices[corner++]);
    }
    first += part.vertex_count;
    source->parts.push_back(std::move(part));
  }
  Document doc;
  doc.path = path;
  doc.format = FileFormat::usd;
  doc.rest = in.positions();
  if (doc.rest.rows() != first) throw Error(path, "USD helper: rest rows do not match the parts");
  doc.topology = std::make_shared<const Topology>(first, faces, path);
  for (uint32_t s = in.u32(); s > 0; --s) {
    std::string name = in.text();
    Positions shape = doc.rest;
    const std::vector<int> rows = in.ints();
    const Positions moved = in.positions();
    if (moved.rows() != static_cast<Eigen::Index>(rows.size()))
      throw Error(path, "USD helper: sculpt rows do not match its positions");
    for (size_t i = 0; i < rows.size(); ++i) {
      if (rows[i] < 0 || rows[i] >= first) throw Error(path, "USD helper: sculpt row out of range");
      shape.row(rows[i]) = moved.row(static_cast<Eigen::Index>(i));
    }
    doc.add_sculpt(std::move(name), shape);
  }
  for (uint32_t n = in.u32(); n > 0; --n) source->notes.push_back(in.text());
  doc.usd = std::move(source);
  return doc;
}

// Parts of a document not read from USD: its glTF nodes, else one mesh named after the file.
void write_new_parts(const Document& doc, PayloadWriter& out) {
  const std::vector<GltfPartInfo> gltf = gltf_parts(doc);
  if (gltf.empty()) {
    const std::string stem = doc.path.empty() ? "mesh" : std::filesystem::path(doc.path).stem().string();
    out.u32(1);
    out.text(stem);
    out.u32(0);
    out.u32(static_cast<size_t>(doc.num_vertices()));
    return;
  }
  out.u32(gltf.size());
  for (const GltfPartInfo& part : gltf) {
    out.text(part.node);
    out.u32(static_cast<size_t>(part.first_vertex));
    out.u32(static_cast<size_t>(part.vertex_count));
  }
}

}  // namespace

bool is_usd_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".usd" || ext == ".usda" || ext == ".usdc" || ext == ".usdz";
}

Document read_usd(const std::string& path) {
  const TempFile payload;
  run_helper({"read", path, payload.path()}, path);
  PayloadReader in(read_file_bytes(payload.path()), path);
  return document_from_payload(path, in);
}

void write_usd(const Document& doc, const std::string& path, bool layer) {
  if (layer && !doc.usd) throw Error(path, "--layer needs a document read from USD");
  PayloadWriter out;
  out.text(!doc.usd ? "new" : layer ? "layer" : "edit");
  out.text(doc.usd ? doc.path : "");
  out.text(path);
  out.positions(doc.rest);
  out.u32(doc.sculpts.size());
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    out.text(doc.sculpts[s].name);
    out.positions(doc.sculpt_positions(static_cast<int>(s)));
  }
  write_new_parts(doc, out);
  std::vector<int> counts;
  for (int f = 0; f < doc.topology->num_faces(); ++f) counts.push_back(doc.topology->face_size(f));
  out.ints(counts);
  out.ints(doc.topology->face_vertices());
  const TempFile payload;
  write_file_atomic(payload.path(), out.bytes());
  run_helper({"write", payload.path()}, path);
}

std::vector<UsdPartInfo> usd_parts(const Document& doc) {
  return doc.usd ? doc.usd->parts : std::vector<UsdPartInfo>{};
}

std::vector<std::string> usd_notes(const Document& doc) {
  return doc.usd ? doc.usd->notes : std::vector<std::string>{};
}

}  // namespace sk
