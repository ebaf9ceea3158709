#include "app/common/transfer_report.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/geometry/shape_distance.h"
#include "core/io/io.h"

namespace sk::cli {

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

ReportRow measure_report_row(const Positions& shape, const Positions& target_rest) {
  const ShapeDistance d = measure_shape_distance(shape, target_rest, ShapeAlignment::none);
  ReportRow row;
  row.max = d.max;
  row.rms = d.rms;
  for (Eigen::Index v = 0; v < target_rest.rows(); ++v) row.held_vertices += shape.row(v) == target_rest.row(v);
  return row;
}

std::string summary_line(const BatchRecord& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%d targets (%d failed, %d skipped), %d shapes, %.3f s", r.targets,
                r.failed, r.skipped, r.shapes, r.seconds);
  return line;
}

void write_report(const std::string& path, const BatchRecord& r) {
  write_file_atomic(path, [&](std::ostream& out) {
    if (lower_extension(path) == ".csv") {
      out << "target,shape,max_displacement,rms_displacement,degenerate_target_faces,"
             "degenerate_source_faces,held_vertices,factor_seconds,seconds\n";
      char number[512];
      for (const ReportRow& row : r.rows) {
        std::snprintf(number, sizeof number, "%.9g,%.9g,%d,%d,%d,%.6f,%.6f", row.max, row.rms,
                      row.degenerate_target_faces, row.degenerate_source_faces, row.held_vertices,
                      row.factor_seconds, row.seconds);
        out << csv_field(row.target) << ',' << csv_field(row.shape) << ',' << number << '\n';
      }
      return;
    }
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const ReportRow& row : r.rows)
      rows.push_back({{"target", row.target}, {"shape", row.shape}, {"max_displacement", row.max},
                      {"rms_displacement", row.rms}, {"degenerate_target_faces", row.degenerate_target_faces},
                      {"degenerate_source_faces", row.degenerate_source_faces},
                      {"held_vertices", row.held_vertices}, {"factor_seconds", row.factor_seconds},
                      {"seconds", row.seconds}});
    const nlohmann::ordered_json report = {
        {"rows", rows},
        {"summary", {{"targets", r.targets}, {"failed", r.failed}, {"skipped", r.skipped},
                     {"shapes", r.shapes}, {"seconds", r.seconds}}}};
    out << report.dump(2) << '\n';
  });
}

}  // namespace sk::cli
