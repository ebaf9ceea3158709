#include "core/io/obj.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

#include "core/base/atomic_file.h"
#include "core/base/error.h"

namespace sk {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits a line (without its terminator) into whitespace-separated tokens up to a '#' comment.
struct Token {
  std::string_view text;
  size_t offset;  // position of the token in the whole file
};

// Fills `tokens` (cleared first: the parser reuses one buffer for every line).
void tokenize(std::string_view line, size_t line_offset, std::vector<Token>& tokens) {
  tokens.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size() || line[i] == '#') break;
    size_t start = i;
    while (i < line.size() && !is_space(line[i]) && line[i] != '#') ++i;
    tokens.push_back({line.substr(start, i - start), line_offset + start});
  }
}

std::string at_line(size_t line) { return "line " + std::to_string(line) + ": "; }

double parse_coordinate(std::string_view text, size_t line, const std::string& path) {
  std::string_view digits = text;
  if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size())
    throw Error(path, at_line(line) + "bad vertex coordinate '" + std::string(text) + "'");
  if (!std::isfinite(value))
    throw Error(path, at_line(line) + "vertex coordinate '" + std::string(text) +
                          "' is not a finite number");
  return value;
}

// Vertex index of a face corner "v", "v/t", "v//n" or "v/t/n": 1-based, or negative (relative).
long parse_corner(std::string_view token, size_t line, const std::string& path) {
  std::string_view index = token.substr(0, token.find('/'));
  long value = 0;
  auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), value);
  if (ec != std::errc() || end != index.data() + index.size() || index.empty())
    throw Error(path, at_line(line) + "bad face corner '" + std::string(token) + "'");
  if (value == 0) throw Error(path, at_line(line) + "face uses vertex index 0 (OBJ is 1-based)");
  return value;
}

// The `vt` (slot 1) or `vn` (slot 2) index of a face corner: 1-based, negative (relative), or 0
// when the corner has none; nullopt when it is not a number.
std::optional<long> corner_attribute(std::string_view token, int slot) {
  for (int k = 0; k < slot; ++k) {
    const size_t slash = token.find('/');
    if (slash == std::string_view::npos) return 0;
    token.remove_prefix(slash + 1);
  }
  token = token.substr(0, token.find('/'));
  if (token.empty()) return 0;
  long value = 0;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || value == 0) return std::nullopt;
  return value;
}

// `count` finite numbers from the start of `tokens` (missing trailing ones are 0), or nullopt.
std::optional<std::vector<double>> side_numbers(const std::vector<Token>& tokens, size_t count, size_t required) {
  if (tokens.size() < required) return std::nullopt;
  std::vector<double> values(count, 0.0);
  for (size_t k = 0; k < count && k < tokens.size(); ++k) {
    std::string_view text = tokens[k].text;
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), values[k]);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(values[k])) return std::nullopt;
  }
  return values;
}

void check_encoding(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) throw Error(path, "file is empty");
  if (bytes.size() >= 2 && ((bytes[0] == '\xFF' && bytes[1] == '\xFE') ||
                            (bytes[0] == '\xFE' && bytes[1] == '\xFF')))
    throw Error(path, "file is UTF-16 text; save it as UTF-8 or ASCII");
  size_t nul = bytes.find('\0');
  if (nul != std::string::npos) {
    size_t line = 1 + static_cast<size_t>(std::count(bytes.begin(), bytes.begin() + nul, '\n'));
    throw Error(path, at_line(line) + "NUL byte: not a text OBJ file (binary or UTF-16?)");
  }
}

void check_material_library(std::string_view rest, size_t line, const std::string& path,
                            std::vector<std::string>& warnings) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(path).parent_path();
  auto exists = [&](std::string_view name) {
    std::error_code ec;
    return fs::exists(folder / std::string(name), ec);
  };
  std::string_view trimmed = rest;
  while (!trimmed.empty() && is_space(trimmed.front())) trimmed.remove_prefix(1);
  while (!trimmed.empty() && is_space(trimmed.back())) trimmed.remove_suffix(1);
  if (trimmed.empty() || exists(trimmed)) return;
  std::vector<Token> tokens;
  tokenize(trimmed, 0, tokens);
  for (const Token& t : tokens)
    if (!exists(t.text))
      warnings.push_back(at_line(line) + "material library '" + std::string(t.text) +
                         "' not found next to the file");
}

// The faces as read, in flat arrays (no allocation per face).
struct PendingFaces {
  std::vector<int> start{0};  // face f's corners are [start[f], start[f + 1])
  std::vector<long> corners;  // resolved 1-based indices (may exceed the count until the end)
  std::vector<long> texcoords, normals;  // per corner, resolved 1-based, 0 when absent
  std::vector<int> material;  // per face
  std::vector<size_t> line;   // per face
  size_t size() const { return material.size(); }
};

bool starts_with_keyword(std::string_view text, std::string_view keyword) {
  return text.size() > keyword.size() && text.substr(0, keyword.size()) == keyword && is_space(text[keyword.size()]);
}

// Resolves the side indices of the faces into `source`: 0-based, −1 when absent. A file whose
// `vt` or `vn` references do not resolve keeps no UVs (or normals), with a warning.
void resolve_side_indices(const PendingFaces& faces, ObjSource& source, bool side_data_ok,
                          std::vector<std::string>& warnings) {
  const long num_texcoords = static_cast<long>(source.texcoords.size() / 2);
  const long num_normals = static_cast<long>(source.normals.size() / 3);
  bool texcoords_ok = side_data_ok, normals_ok = side_data_ok;
  for (long t : faces.texcoords) texcoords_ok = texcoords_ok && t >= 0 && t <= num_texcoords;
  for (long n : faces.normals) normals_ok = normals_ok && n >= 0 && n <= num_normals;
  source.face_material = faces.material;
  source.corner_texcoord.reserve(faces.corners.size());
  source.corner_normal.reserve(faces.corners.size());
  for (size_t k = 0; k < faces.corners.size(); ++k) {
    source.corner_texcoord.push_back(static_cast<int>(faces.texcoords[k]) - 1);
    source.corner_normal.push_back(static_cast<int>(faces.normals[k]) - 1);
  }
  if (!texcoords_ok) {
    warnings.push_back("texture coordinates (vt) are malformed or out of range: UVs are not kept");
    source.texcoords.clear();
  }
  if (!normals_ok) {
    warnings.push_back("normals (vn) are malformed or out of range: file normals are not kept");
    source.normals.clear();
  }
  if (source.texcoords.empty()) std::fill(source.corner_texcoord.begin(), source.corner_texcoord.end(), -1);
  if (source.normals.empty()) std::fill(source.corner_normal.begin(), source.corner_normal.end(), -1);
}

std::shared_ptr<Topology> make_topology(long num_vertices, const std::vector<int>& start,
                                       const std::vector<int>& corners, const std::string& path) {
  std::vector<std::vector<int>> face_lists(start.size() - 1);
  for (size_t f = 0; f + 1 < start.size(); ++f)
    face_lists[f].assign(corners.begin() + start[f], corners.begin() + start[f + 1]);
  return std::make_shared<Topology>(static_cast<int>(num_vertices), face_lists, path);
}

// Parses one `v` line's coordinates as the full parser does; false where that would throw.
bool plain_coordinates(std::string_view line, std::vector<Token>& tokens, double* xyz) {
  tokenize(line.substr(1), 0, tokens);
  if (tokens.size() < 3) return false;
  for (int k = 0; k < 3; ++k) {
    std::string_view digits = tokens[static_cast<size_t>(k)].text;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), xyz[k]);
    if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(xyz[k])) return false;
  }
  return true;
}

// Whether one `f` line's vertex indices are exactly `face` (1-based, in order, none relative).
bool plain_face(std::string_view line, std::vector<Token>& tokens, std::span<const int> face) {
  tokenize(line.substr(1), 0, tokens);
  if (tokens.size() != face.size()) return false;
  for (size_t k = 0; k < face.size(); ++k) {
    const std::string_view index = tokens[k].text.substr(0, tokens[k].text.find('/'));
    long value = 0;
    auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), value);
    if (ec != std::errc() || end != index.data() + index.size() || value != face[k] + 1L) return false;
  }
  return true;
}

// The positions of a shape file whose faces are exactly `rest`'s and whose every line the full
// parser would take without a warning or an error; nullopt otherwise (the full parser then gives
// the file's message). Side data (vt, vn, usemtl, mtllib) is skipped: a sculpt keeps positions only.
std::optional<Positions> plain_shape_positions(std::string_view bytes, const Topology& rest) {
  Positions x(rest.num_vertices(), 3);
  Eigen::Index vertices = 0;
  int faces = 0;
  std::vector<Token> tokens;
  size_t pos = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view text = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (text.size() < 2 || !is_space(text[1])) {
      if (text == "v" || text == "f") return std::nullopt;
      continue;  // comments, vt, vn, usemtl, mtllib and other keywords
    }
    if (text[0] == 'v') {
      double xyz[3];
      if (vertices == x.rows() || !plain_coordinates(text, tokens, xyz)) return std::nullopt;
      x.row(vertices++) << xyz[0], xyz[1], xyz[2];
    } else if (text[0] == 'f') {
      if (faces == rest.num_faces() || !plain_face(text, tokens, rest.face(faces))) return std::nullopt;
      ++faces;
    }
  }
  if (vertices != x.rows() || faces != rest.num_faces()) return std::nullopt;
  return x;
}

}  // namespace

Positions read_obj_shape(const std::string& path, const TopologyPtr& rest, const std::string& rest_name) {
  std::string bytes = read_file_bytes(path);
  check_encoding(bytes, path);
  if (std::optional<Positions> x = plain_shape_positions(bytes, *rest)) return std::move(*x);
  const Document shape = parse_obj(std::move(bytes), path, rest);
  check_same_connectivity(*shape.topology, path, *rest, rest_name);
  return shape.rest;
}

Document parse_obj(std::string bytes, const std::string& path, TopologyPtr same_as) {
  check_encoding(bytes, path);
  auto source = std::make_shared<ObjSource>();
  std::vector<double> coords;
  PendingFaces faces;
  std::vector<Token> tokens;
  Document doc;
  size_t skipped_faces = 0, first_skipped_line = 0;
  int material = -1;          // the current usemtl group
  bool side_data_ok = true;   // every vt/vn line and corner reference parsed

  size_t pos = bytes.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte order mark
  for (size_t line = 1; pos < bytes.size(); ++line) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    const std::string_view text(bytes.data() + pos, end - pos);
    const size_t line_offset = pos;
    pos = end + 1;
    if (text.size() > 7 && text.substr(0, 6) == "mtllib" && is_space(text[6])) {
      check_material_library(text.substr(7), line, path, doc.warnings);
      continue;
    }
    if (starts_with_keyword(text, "vt") || starts_with_keyword(text, "vn")) {
      const bool uv = text[1] == 't';
      tokenize(text.substr(3), 0, tokens);
      auto values = side_numbers(tokens, uv ? 2 : 3, uv ? 1 : 3);
      side_data_ok = side_data_ok && values.has_value();
      std::vector<double>& list = uv ? source->texcoords : source->normals;
      if (values) list.insert(list.end(), values->begin(), values->end());
      continue;
    }
    if (starts_with_keyword(text, "usemtl")) {
      tokenize(text.substr(7), 0, tokens);
      const std::string name = tokens.empty() ? std::string() : std::string(tokens[0].text);
      auto it = std::find(source->materials.begin(), source->materials.end(), name);
      if (it == source->materials.end()) it = source->materials.insert(it, name);
      material = static_cast<int>(it - source->materials.begin());
      continue;
    }
    if (text.size() < 2 || !is_space(text[1])) {
      if (text == "v") throw Error(path, at_line(line) + "vertex needs x y z coordinates");
      if (text.size() == 1 && text[0] == 'f') {  // bare "f"
        ++skipped_faces;
        if (!first_skipped_line) first_skipped_line = line;
      }
      continue;
    }
    if (text[0] == 'v') {
      tokenize(text.substr(1), line_offset + 1, tokens);
      if (tokens.size() < 3) throw Error(path, at_line(line) + "vertex needs x y z coordinates");
      for (int k = 0; k < 3; ++k) coords.push_back(parse_coordinate(tokens[k].text, line, path));
      source->coord_begin.push_back(tokens[0].offset);
      source->coord_end.push_back(tokens[2].offset + tokens[2].text.size());
    } else if (text[0] == 'f') {
      tokenize(text.substr(1), 0, tokens);
      if (tokens.size() < 3) {
        ++skipped_faces;
        if (!first_skipped_line) first_skipped_line = line;
        continue;
      }
      const long count = static_cast<long>(coords.size() / 3);
      for (const Token& t : tokens) {
        auto resolve_side = [&](int slot, long side_count) -> long {
          const std::optional<long> index = corner_attribute(t.text, slot);
          side_data_ok = side_data_ok && index.has_value();
          const long value = index.value_or(0);
          return value < 0 ? value + side_count + 1 : value;
        };
        faces.texcoords.push_back(resolve_side(1, static_cast<long>(source->texcoords.size() / 2)));
        faces.normals.push_back(resolve_side(2, static_cast<long>(source->normals.size() / 3)));
        long index = parse_corner(t.text, line, path);
        if (index < 0) {
          index += count + 1;
          if (index < 1)
            throw Error(path, at_line(line) + "relative vertex index " + std::string(t.text) +
                                  " points before the first vertex");
        }
        faces.corners.push_back(index);
      }
      faces.start.push_back(static_cast<int>(faces.corners.size()));
      faces.material.push_back(material);
      faces.line.push_back(line);
    }
  }
  const long num_vertices = static_cast<long>(coords.size() / 3);
  if (num_vertices == 0) throw Error(path, "no vertices (no 'v' lines)");
  if (faces.size() == 0) throw Error(path, "no faces (no 'f' lines with 3 or more vertices)");
  if (skipped_faces)
    doc.warnings.push_back("skipped " + std::to_string(skipped_faces) +
                           " face line(s) with fewer than 3 vertices (first at line " +
                           std::to_string(first_skipped_line) + ")");

  std::vector<int> corners(faces.corners.size());  // 0-based
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = faces.start[f]; k < faces.start[f + 1]; ++k) {
      const long index = faces.corners[static_cast<size_t>(k)];
      if (index > num_vertices)
        throw Error(path, at_line(faces.line[f]) + "face uses vertex " + std::to_string(index) +
                              " but the file has " + std::to_string(num_vertices) + " vertices");
      corners[static_cast<size_t>(k)] = static_cast<int>(index - 1);
    }

  resolve_side_indices(faces, *source, side_data_ok, doc.warnings);
  source->bytes = std::move(bytes);
  source->parsed = Eigen::Map<const Positions>(coords.data(), num_vertices, 3);
  doc.path = path;
  doc.format = FileFormat::obj;
  doc.rest = source->parsed;
  const bool shared = same_as && same_as->num_vertices() == num_vertices &&
                      same_as->face_start() == faces.start && same_as->face_vertices() == corners;
  doc.topology = shared ? std::move(same_as) : make_topology(num_vertices, faces.start, corners, path);
  source->faces = doc.topology;
  if (int isolated = doc.topology->num_isolated_vertices(); isolated > 0)
    doc.warnings.push_back(std::to_string(isolated) + " vertices are used by no face");
  if (!doc.topology->non_manifold_faces().empty())
    doc.warnings.push_back(std::to_string(doc.topology->non_manifold_faces().size()) +
                           " non-manifold or inconsistently oriented faces");
  doc.obj = std::move(source);
  return doc;
}

Document read_obj(const std::string& path, TopologyPtr same_as) {
  return parse_obj(read_file_bytes(path), path, std::move(same_as));
}

namespace {

void append_number(std::string& out, double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, end);
}

void append_xyz(std::string& out, const Positions& positions, Eigen::Index row) {
  for (int k = 0; k < 3; ++k) {
    if (k) out += ' ';
    append_number(out, positions(row, k));
  }
}

bool same_bits(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

}  // namespace

std::string format_obj_shape(const ObjSource& source, const Positions& positions) {
  const size_t n = source.coord_begin.size();
  std::string out;
  out.reserve(source.bytes.size() + n * 8);
  size_t copied = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    bool unchanged = true;
    for (int k = 0; k < 3; ++k)
      unchanged = unchanged && same_bits(positions(row, k), source.parsed(row, k));
    if (unchanged) continue;  // the original text stays in the copied span
    out.append(source.bytes, copied, source.coord_begin[i] - copied);
    append_xyz(out, positions, row);
    copied = source.coord_end[i];
  }
  out.append(source.bytes, copied, std::string::npos);
  return out;
}

std::string format_plain_obj(const Topology& topology, const Positions& positions) {
  std::string out = "# written by sculptkit\n";
  out.reserve(static_cast<size_t>(positions.rows()) * 40 + topology.face_vertices().size() * 8);
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    out += "v ";
    append_xyz(out, positions, i);
    out += '\n';
  }
  for (int f = 0; f < topology.num_faces(); ++f) {
    out += 'f';
    for (int v : topology.face(f)) {
      out += ' ';
      out += std::to_string(v + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace sk
