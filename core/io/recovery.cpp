#include "core/io/recovery.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <new>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/error.h"

namespace sk {
namespace {

static_assert(std::endian::native == std::endian::little, "the recovery format is little-endian");

constexpr std::string_view kMagic{"SKRECOV\n", 8};
// Version 2 checksums words (Checksum); version 1 files, checksummed bytewise, are still read.
constexpr std::uint32_t kVersion = 2;
constexpr std::uint32_t kBytewiseChecksumVersion = 1;
constexpr size_t kChunkHeader = 4 + 8;
constexpr size_t kXyz = 3 * sizeof(double);
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull, kFnvPrime = 0x100000001b3ull;

std::uint64_t fnv1a_bytewise(std::string_view data) {
  std::uint64_t hash = kFnvOffset;
  for (unsigned char c : data) hash = (hash ^ c) * kFnvPrime;
  return hash;
}

// FNV-1a over 8-byte little-endian words (the last one zero-padded), then the byte count: eight
// times fewer steps than bytewise FNV-1a. Each step is a bijection of the state, so a change
// confined to one word always changes the checksum.
class Checksum {
 public:
  void add(std::string_view data) {
    length_ += data.size();
    while (!data.empty() && partial_size_ > 0) take_partial(data);
    for (; data.size() >= 8; data.remove_prefix(8)) {
      std::uint64_t word;
      std::memcpy(&word, data.data(), 8);
      mix(word);
    }
    while (!data.empty()) take_partial(data);
  }
  std::uint64_t value() const {
    Checksum end = *this;
    if (end.partial_size_ > 0) end.mix(end.partial_);
    end.mix(length_);
    return end.hash_;
  }

 private:
  void mix(std::uint64_t word) { hash_ = (hash_ ^ word) * kFnvPrime; }
  void take_partial(std::string_view& data) {
    partial_ |= std::uint64_t{static_cast<unsigned char>(data[0])} << (8 * partial_size_);
    data.remove_prefix(1);
    if (++partial_size_ == 8) {
      mix(partial_);
      partial_ = 0;
      partial_size_ = 0;
    }
  }
  std::uint64_t hash_ = kFnvOffset, length_ = 0, partial_ = 0;
  size_t partial_size_ = 0;
};

// A recovery file as pieces to write one after another: the writer's own small buffers and views
// of the document's big arrays (rest, moved rows), which must outlive it.
struct RecoveryPieces {
  std::vector<std::string> owned;
  std::vector<std::string_view> pieces;
};

// Appends chunks; sizes are patched in when a chunk ends. Big arrays are kept as views (put_view),
// so a file is never joined in memory.
class ChunkWriter {
 public:
  ChunkWriter() {
    start_owned();
    put_bytes(kMagic.data(), kMagic.size());
    put(kVersion);
  }
  void begin(const char (&tag)[5]) {
    put_bytes(tag, 4);
    size_at_ = {owned_.size() - 1, owned_.back().size()};
    put(std::uint64_t{0});
    chunk_start_ = length_;
  }
  void end() {
    const std::uint64_t size = length_ - chunk_start_;
    std::memcpy(&owned_[size_at_.first][size_at_.second], &size, sizeof size);
  }
  template <class T>
  void put(T value) {
    put_bytes(&value, sizeof value);
  }
  void put_bytes(const void* data, size_t size) {
    owned_.back().append(static_cast<const char*>(data), size);
    length_ += size;
  }
  // Bytes that stay valid and unchanged until the pieces are written.
  void put_view(const void* data, size_t size) {
    order_.push_back({-1, std::string_view(static_cast<const char*>(data), size)});
    length_ += size;
    start_owned();
  }
  void put_string(const std::string& text) {
    put(static_cast<std::uint32_t>(text.size()));
    put_bytes(text.data(), text.size());
  }
  RecoveryPieces finish() {
    Checksum checksum;
    for (std::string_view piece : views(owned_)) checksum.add(piece);
    begin("END ");
    put(checksum.value());
    end();
    RecoveryPieces out{std::move(owned_), {}};
    out.pieces = views(out.owned);
    return out;
  }

 private:
  struct Piece {
    int owned = -1;  // index into owned_, or −1 for `external`
    std::string_view external;
  };
  void start_owned() {
    owned_.emplace_back();
    order_.push_back({static_cast<int>(owned_.size() - 1), {}});
  }
  // The pieces in order, the owned ones viewed in `owned` (owned_, or where it was moved to).
  std::vector<std::string_view> views(const std::vector<std::string>& owned) const {
    std::vector<std::string_view> out;
    for (const Piece& piece : order_) out.push_back(piece.owned >= 0 ? std::string_view(owned[piece.owned]) : piece.external);
    return out;
  }
  std::vector<std::string> owned_;
  std::vector<Piece> order_;
  std::pair<size_t, size_t> size_at_{0, 0};  // where the open chunk's size goes: owned_ index, offset
  std::uint64_t length_ = 0, chunk_start_ = 0;
};

// Bounds-checked reads from one chunk's payload.
class ChunkReader {
 public:
  ChunkReader(std::string_view data, const std::string& where, std::string_view tag)
      : data_(data), where_(where), tag_(tag) {}

  template <class T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::string_view take(size_t size) {
    if (size > data_.size()) fail("is shorter than its contents");
    std::string_view part = data_.substr(0, size);
    data_.remove_prefix(size);
    return part;
  }
  // A u32 count of items of `item_size` bytes each, checked against the bytes that are left.
  size_t count(size_t item_size) {
    const size_t n = get<std::uint32_t>();
    if (n > data_.size() / item_size) fail("declares " + std::to_string(n) + " items, more than it holds");
    return n;
  }
  // A u32 length and that many bytes.
  std::string string() { return std::string(take(count(1))); }
  // `n` strictly ascending vertex indices below `limit`.
  std::vector<int> ascending_indices(size_t n, int limit) {
    std::vector<int> indices(n);
    for (size_t i = 0; i < n; ++i) {
      const std::uint32_t v = get<std::uint32_t>();
      if (v >= static_cast<std::uint32_t>(limit) || (i > 0 && static_cast<int>(v) <= indices[i - 1]))
        fail("has vertex indices that are out of range or not ascending");
      indices[i] = static_cast<int>(v);
    }
    return indices;
  }
  void read_rows(Positions& x, int row, size_t rows) {
    std::memcpy(x.row(row).data(), take(rows * kXyz).data(), rows * kXyz);
  }
  size_t left() const { return data_.size(); }
  void finish() const {
    if (!data_.empty()) fail("has " + std::to_string(data_.size()) + " unexpected extra bytes");
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(where_, "corrupt recovery file: " + std::string(tag_) + " chunk " + problem);
  }

 private:
  std::string_view data_;
  const std::string& where_;
  std::string_view tag_;
};

struct Chunk {
  std::string_view tag, payload;
  size_t offset = 0;  // of the tag
};

// Splits the file into chunks, checking the header, the bounds of every chunk and the hash.
std::vector<Chunk> split_chunks(std::string_view bytes, const std::string& where) {
  const std::string_view head = bytes.substr(0, kMagic.size());
  if (head != kMagic.substr(0, head.size())) throw Error(where, "not a sculptkit recovery file");
  if (bytes.size() < kMagic.size() + sizeof kVersion)
    throw Error(where, "truncated recovery file (" + std::to_string(bytes.size()) + " bytes)");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + kMagic.size(), sizeof version);
  if (version != kVersion && version != kBytewiseChecksumVersion)
    throw Error(where, "recovery file version " + std::to_string(version) +
                           " is not supported (expected " + std::to_string(kVersion) + ")");
  std::vector<Chunk> chunks;
  size_t at = kMagic.size() + sizeof kVersion;
  while (chunks.empty() || chunks.back().tag != "END ") {
    if (bytes.size() - at < kChunkHeader)
      throw Error(where, "truncated recovery file (no end marker after " + std::to_string(at) + " bytes)");
    std::uint64_t size;
    std::memcpy(&size, bytes.data() + at + 4, sizeof size);
    if (size > bytes.size() - at - kChunkHeader)
      throw Error(where, "truncated recovery file (chunk '" + std::string(bytes.substr(at, 4)) +
                             "' at byte " + std::to_string(at) + " runs past the end)");
    chunks.push_back({bytes.substr(at, 4), bytes.substr(at + kChunkHeader, size), at});
    at += kChunkHeader + size;
  }
  if (at != bytes.size())
    throw Error(where, "corrupt recovery file: " + std::to_string(bytes.size() - at) +
                           " bytes after the end marker");
  ChunkReader end(chunks.back().payload, where, "END");
  const std::uint64_t stored = end.get<std::uint64_t>();
  end.finish();
  const std::string_view checked = bytes.substr(0, chunks.back().offset);
  if (version == kBytewiseChecksumVersion ? stored != fnv1a_bytewise(checked) : [&] {
        Checksum checksum;
        checksum.add(checked);
        return stored != checksum.value();
      }())
    throw Error(where, "corrupt recovery file: checksum mismatch");
  return chunks;
}

void check_finite(const Positions& x, const std::string& where, const char* what) {
  if (!x.allFinite()) throw Error(where, std::string("cannot write recovery: ") + what + " has non-finite positions");
}

void check_parts(const RecoveryParts& parts, int n, const std::string& where) {
  if (parts.hidden.size() != parts.parts.size() || parts.locked.size() != parts.parts.size())
    throw Error(where, "cannot write recovery: " + std::to_string(parts.parts.size()) +
                           " parts but not one hidden and locked flag for each");
  for (const Part& part : parts.parts)
    if (part.first_vertex < 0 || part.vertex_count < 0 || part.vertex_count > n - part.first_vertex)
      throw Error(where, "cannot write recovery: part '" + part.node + "' lies outside the mesh's " +
                             std::to_string(n) + " vertices");
}

void put_parts(ChunkWriter& out, const RecoveryParts& parts) {
  for (size_t p = 0; p < parts.parts.size(); ++p) {
    const Part& part = parts.parts[p];
    out.begin("PART");
    out.put_string(part.node);
    out.put_string(part.mesh);
    out.put(static_cast<std::uint32_t>(part.first_vertex));
    out.put(static_cast<std::uint32_t>(part.vertex_count));
    out.put(static_cast<std::uint8_t>((parts.hidden[p] ? 1 : 0) | (parts.locked[p] ? 2 : 0)));
    out.put(static_cast<std::uint32_t>(part.sculpts.size()));
    for (const std::string& sculpt : part.sculpts) out.put_string(sculpt);
    out.end();
  }
}

void get_part(ChunkReader& in, int n, RecoveryParts& parts) {
  Part part;
  part.node = in.string();
  part.mesh = in.string();
  const std::uint32_t first = in.get<std::uint32_t>(), count = in.get<std::uint32_t>();
  if (first > static_cast<std::uint32_t>(n) || count > static_cast<std::uint32_t>(n) - first)
    in.fail("'" + part.node + "' lies outside the mesh's " + std::to_string(n) + " vertices");
  part.first_vertex = static_cast<int>(first);
  part.vertex_count = static_cast<int>(count);
  const auto flags = in.get<std::uint8_t>();
  if (flags > 3) in.fail("'" + part.node + "' has unknown flags");
  // Each sculpt name takes at least its 4-byte length.
  for (size_t s = in.count(sizeof(std::uint32_t)); s > 0; --s) part.sculpts.push_back(in.string());
  in.finish();
  parts.parts.push_back(std::move(part));
  parts.hidden.push_back((flags & 1) != 0);
  parts.locked.push_back((flags & 2) != 0);
}

}  // namespace

namespace {

RecoveryPieces encode_pieces(const Document& doc, const VertexWeights& selection, int active_sculpt,
                             const std::string& where, const RecoveryParts& parts) {
  if (!doc.topology) throw Error(where, "cannot write recovery: the document has no mesh");
  const Topology& topology = *doc.topology;
  const int n = topology.num_vertices();
  if (doc.rest.rows() != n)
    throw Error(where, "cannot write recovery: rest has " + std::to_string(doc.rest.rows()) +
                           " vertices, the mesh " + std::to_string(n));
  check_finite(doc.rest, where, "rest");
  for (const Sculpt& sculpt : doc.sculpts) {
    if (sculpt.shape.vertex_count() != n)
      throw Error(where, "cannot write recovery: sculpt '" + sculpt.name + "' has " +
                             std::to_string(sculpt.shape.vertex_count()) + " vertices, the mesh " +
                             std::to_string(n));
    check_finite(sculpt.shape.moved_positions(), where, ("sculpt '" + sculpt.name + "'").c_str());
  }
  if (selection.size() != 0 && selection.size() != n)
    throw Error(where, "cannot write recovery: the selection has " + std::to_string(selection.size()) +
                           " weights, the mesh " + std::to_string(n) + " vertices");
  if (selection.size() != 0 && !(selection.array() >= 0 && selection.array() <= 1).all())
    throw Error(where, "cannot write recovery: selection weights must lie in [0, 1]");
  if (active_sculpt < -1 || active_sculpt >= static_cast<int>(doc.sculpts.size()))
    throw Error(where, "cannot write recovery: active sculpt " + std::to_string(active_sculpt) +
                           " does not exist");
  check_parts(parts, n, where);

  ChunkWriter out;
  out.begin("PATH");
  out.put_bytes(doc.path.data(), doc.path.size());
  out.end();
  out.begin("FRMT");
  out.put(static_cast<std::uint8_t>(doc.format));
  out.end();
  out.begin("TOPO");
  out.put(static_cast<std::uint32_t>(n));
  out.put(static_cast<std::uint32_t>(topology.num_faces()));
  for (int f = 0; f < topology.num_faces(); ++f) out.put(static_cast<std::uint32_t>(topology.face_size(f)));
  for (int v : topology.face_vertices()) out.put(static_cast<std::uint32_t>(v));
  out.end();
  out.begin("REST");
  out.put_view(doc.rest.data(), n * kXyz);
  out.end();
  for (const Sculpt& sculpt : doc.sculpts) {
    const std::vector<int>& moved = sculpt.shape.moved_rows();
    out.begin("SCLP");
    out.put(static_cast<std::uint32_t>(sculpt.name.size()));
    out.put_bytes(sculpt.name.data(), sculpt.name.size());
    out.put(static_cast<std::uint32_t>(moved.size()));
    static_assert(sizeof(int) == sizeof(std::uint32_t));  // moved rows are ≥ 0: their bytes are the u32 indices
    out.put_view(moved.data(), moved.size() * sizeof(int));
    out.put_view(sculpt.shape.moved_positions().data(), moved.size() * kXyz);
    out.end();
  }
  const std::vector<int> selected = selection.size() ? selected_vertices(selection) : std::vector<int>{};
  out.begin("SELW");
  out.put(static_cast<std::uint32_t>(selected.size()));
  for (int v : selected) out.put(static_cast<std::uint32_t>(v));
  for (int v : selected) out.put(selection[v]);
  out.end();
  out.begin("ACTV");
  out.put(static_cast<std::int32_t>(active_sculpt));
  out.end();
  put_parts(out, parts);
  return out.finish();
}

}  // namespace

std::string encode_recovery(const Document& doc, const VertexWeights& selection, int active_sculpt,
                            const std::string& where, const RecoveryParts& parts) {
  std::string bytes;
  for (std::string_view piece : encode_pieces(doc, selection, active_sculpt, where, parts).pieces) bytes += piece;
  return bytes;
}

RecoveryState decode_recovery(const std::string& bytes, const std::string& where) {
  const std::vector<Chunk> chunks = split_chunks(bytes, where);
  size_t next = 0;
  auto expect = [&](std::string_view tag) {
    if (chunks[next].tag != tag)
      throw Error(where, "corrupt recovery file: found chunk '" + std::string(chunks[next].tag) +
                             "' where '" + std::string(tag) + "' belongs");
    return ChunkReader(chunks[next++].payload, where, tag);
  };

  RecoveryState state;
  Document& doc = state.document;
  {
    ChunkReader path = expect("PATH");
    doc.path = std::string(path.take(chunks[next - 1].payload.size()));
  }
  {
    ChunkReader format = expect("FRMT");
    const auto value = format.get<std::uint8_t>();
    if (value > static_cast<std::uint8_t>(FileFormat::glb)) format.fail("has an unknown file format");
    doc.format = static_cast<FileFormat>(value);
    format.finish();
  }
  int n = 0;
  {
    ChunkReader topo = expect("TOPO");
    const std::uint32_t vertices = topo.get<std::uint32_t>();
    // The rest chunk must hold every vertex: this bounds the vertex count by the file size
    // before the mesh is built.
    if (vertices > static_cast<std::uint32_t>(std::numeric_limits<int>::max()) ||
        chunks[next].tag != "REST" || chunks[next].payload.size() != vertices * std::uint64_t{kXyz})
      topo.fail("declares " + std::to_string(vertices) + " vertices that the REST chunk does not hold");
    n = static_cast<int>(vertices);
    // Each face takes at least 16 bytes (its size and three indices).
    std::vector<std::vector<int>> faces(topo.count(4 * sizeof(std::uint32_t)));
    std::vector<std::uint32_t> sizes(faces.size());
    std::uint64_t total = 0;
    for (auto& size : sizes) {
      size = topo.get<std::uint32_t>();
      if (size < 3) topo.fail("has a face with " + std::to_string(size) + " vertices");
      total += size;
    }
    if (total * sizeof(std::uint32_t) != topo.left())
      topo.fail("holds " + std::to_string(topo.left()) + " bytes of face indices, not " +
                std::to_string(total * sizeof(std::uint32_t)));
    for (size_t f = 0; f < faces.size(); ++f) faces[f].resize(sizes[f]);
    for (auto& face : faces)
      for (int& v : face) {
        const std::uint32_t index = topo.get<std::uint32_t>();
        if (index >= vertices) topo.fail("uses vertex " + std::to_string(index) + " of " + std::to_string(n));
        v = static_cast<int>(index);
      }
    topo.finish();
    doc.topology = std::make_shared<Topology>(n, faces, where);
  }
  {
    ChunkReader rest = expect("REST");
    doc.rest.resize(n, 3);
    rest.read_rows(doc.rest, 0, n);
    rest.finish();
    if (!doc.rest.allFinite()) rest.fail("has non-finite positions");
  }
  while (chunks[next].tag == "SCLP") {
    ChunkReader sculpt = expect("SCLP");
    std::string name(sculpt.take(sculpt.count(1)));
    const auto moved = sculpt.ascending_indices(sculpt.count(sizeof(std::uint32_t) + kXyz), n);
    Positions rows(static_cast<Eigen::Index>(moved.size()), 3);
    if (!moved.empty()) sculpt.read_rows(rows, 0, moved.size());
    sculpt.finish();
    if (!rows.allFinite()) sculpt.fail("'" + name + "' has non-finite positions");
    SculptShape shape(doc.rest, doc.rest);
    shape.set_rows(doc.rest, moved, rows);
    doc.sculpts.push_back({std::move(name), std::move(shape)});
  }
  {
    ChunkReader selection = expect("SELW");
    const auto selected = selection.ascending_indices(selection.count(sizeof(std::uint32_t) + sizeof(double)), n);
    state.selection = VertexWeights::Zero(n);
    for (int v : selected) {
      const double w = selection.get<double>();
      if (!(w >= 0 && w <= 1)) selection.fail("has a weight outside [0, 1]");
      state.selection[v] = w;
    }
    selection.finish();
  }
  {
    ChunkReader active = expect("ACTV");
    state.active_sculpt = active.get<std::int32_t>();
    active.finish();
    if (state.active_sculpt < -1 || state.active_sculpt >= static_cast<int>(doc.sculpts.size()))
      active.fail("names sculpt " + std::to_string(state.active_sculpt) + " of " +
                  std::to_string(doc.sculpts.size()));
  }
  while (chunks[next].tag == "PART") {
    ChunkReader part = expect("PART");
    get_part(part, n, state.parts);
  }
  expect("END ");
  return state;
}

void write_recovery(const std::string& path, const Document& doc, const VertexWeights& selection,
                    int active_sculpt, const RecoveryParts& parts) {
  const RecoveryPieces file = encode_pieces(doc, selection, active_sculpt, path, parts);
  write_file_atomic(path, file.pieces);
}

RecoveryState read_recovery(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  try {
    return decode_recovery(bytes, path);
  } catch (const std::bad_alloc&) {
    // Every count is bounded by the file size, but a valid file can still hold more full sculpt
    // shapes than fit in memory.
    throw Error(path, "recovery file needs more memory than is available");
  }
}

}  // namespace sk
