#include "app/common/transfer_report.h"

#include <cstdio>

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

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else out += c;
  }
  return out + "\"";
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
    char number[512];
    if (lower_extension(path) == ".csv") {
      out << "target,shape,max_displacement,rms_displacement,degenerate_target_faces,"
             "degenerate_source_faces,held_vertices,factor_seconds,seconds\n";
      for (const ReportRow& row : r.rows) {
        std::snprintf(number, sizeof number, "%.9g,%.9g,%d,%d,%d,%.6f,%.6f", row.max, row.rms,
                      row.degenerate_target_faces, row.degenerate_source_faces, row.held_vertices,
                      row.factor_seconds, row.seconds);
        out << csv_field(row.target) << ',' << csv_field(row.shape) << ',' << number << '\n';
      }
      out << "# summary: " << summary_line(r) << '\n';
      return;
    }
    out << "{\n  \"rows\": [";
    for (size_t i = 0; i < r.rows.size(); ++i) {
      const ReportRow& row = r.rows[i];
      std::snprintf(number, sizeof number,
                    "\"max_displacement\": %.9g, \"rms_displacement\": %.9g, \"degenerate_target_faces\": %d, "
                    "\"degenerate_source_faces\": %d, \"held_vertices\": %d, \"factor_seconds\": %.6f, "
                    "\"seconds\": %.6f}",
                    row.max, row.rms, row.degenerate_target_faces, row.degenerate_source_faces,
                    row.held_vertices, row.factor_seconds, row.seconds);
      out << (i ? ",\n    " : "\n    ") << "{\"target\": " << json_string(row.target)
          << ", \"shape\": " << json_string(row.shape) << ", " << number;
    }
    std::snprintf(number, sizeof number,
                  "\"targets\": %d, \"failed\": %d, \"skipped\": %d, \"shapes\": %d, \"seconds\": %.3f",
                  r.targets, r.failed, r.skipped, r.shapes, r.seconds);
    out << "\n  ],\n  \"summary\": {" << number << "}\n}\n";
  });
}

}  // namespace sk::cli
