#include "core/mesh/selection.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/error.h"

namespace sk {
namespace {

bool parse_double(std::string_view text, double& value) {
  auto begin = text.data(), end = text.data() + text.size();
  auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::string_view trim(std::string_view s) {
  const char* space = " \t\r\n";
  size_t b = s.find_first_not_of(space);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(space) - b + 1);
}

}  // namespace

VertexWeights parse_selection_spec(const std::string& spec, const Positions& positions) {
  const int n = static_cast<int>(positions.rows());
  if (spec == "all") return VertexWeights::Ones(n);
  if (spec.rfind("file:", 0) == 0) {
    const std::string path = spec.substr(5);
    return parse_selection_text(read_file_bytes(path), n, path);
  }
  if (spec.rfind("sphere:", 0) == 0) {
    auto parts = split(std::string_view(spec).substr(7), ',');
    double v[4];
    bool ok = parts.size() == 4;
    for (size_t i = 0; ok && i < 4; ++i) ok = parse_double(trim(parts[i]), v[i]);
    if (!ok || v[3] < 0)
      throw Error(spec, "expected sphere:x,y,z,r with four finite numbers and r >= 0");
    const Eigen::RowVector3d centre(v[0], v[1], v[2]);
    VertexWeights w(n);
    for (int i = 0; i < n; ++i) w[i] = (positions.row(i) - centre).norm() <= v[3] ? 1.0 : 0.0;
    return w;
  }
  throw Error(spec, "unknown selection; use all, sphere:x,y,z,r or file:PATH");
}

VertexWeights parse_selection_text(const std::string& text, int num_vertices,
                                   const std::string& source) {
  VertexWeights w = VertexWeights::Zero(num_vertices);
  int line_number = 0;
  for (std::string_view line : split(text, '\n')) {
    ++line_number;
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    size_t gap = line.find_first_of(" \t,");
    std::string_view index_text = line.substr(0, gap);
    std::string_view weight_text = gap == std::string_view::npos ? "" : trim(line.substr(gap + 1));
    long long index = -1;
    auto r = std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
    if (r.ec != std::errc() || r.ptr != index_text.data() + index_text.size())
      throw Error(where, "expected a vertex index, got '" + std::string(index_text) + "'");
    if (index < 0 || index >= num_vertices)
      throw Error(where, "vertex index " + std::to_string(index) + " out of range (mesh has " +
                             std::to_string(num_vertices) + " vertices)");
    double weight = 1.0;
    if (!weight_text.empty() && (!parse_double(weight_text, weight) || weight < 0 || weight > 1))
      throw Error(where, "weight must be a number in [0, 1], got '" + std::string(weight_text) + "'");
    w[index] = weight;
  }
  return w;
}

std::string format_selection_text(const VertexWeights& weights) {
  std::ostringstream out;
  out.precision(17);
  for (int i = 0; i < weights.size(); ++i)
    if (weights[i] > 0) out << i << ' ' << weights[i] << '\n';
  return out.str();
}

std::vector<int> selected_vertices(const VertexWeights& weights) {
  std::vector<int> indices;
  for (int i = 0; i < weights.size(); ++i)
    if (weights[i] > 0) indices.push_back(i);
  return indices;
}

}  // namespace sk
