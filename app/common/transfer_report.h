// The batch transfer report shared by sculptkit-cli transfer and sculptkit-farm (through the
// Python module): one row per (target, shape), a summary, written as CSV or JSON.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk::cli {

// One report row: a transferred shape measured against its target's rest.
struct ReportRow {
  std::string target, shape;
  double max = 0, rms = 0;
  int degenerate_target_faces = 0, degenerate_source_faces = 0, held_vertices = 0;
  double factor_seconds = 0, seconds = 0;  // the target's factorization; this shape's share
};

struct BatchRecord {
  std::vector<ReportRow> rows;
  int targets = 0, failed = 0, skipped = 0, shapes = 0;
  double seconds = 0;
};

// Inputs: the transferred shape and its target's rest (n × 3 each). Output: the row's max and RMS
// displacement from the rest and its vertices held exactly at the rest; the caller fills the rest.
ReportRow measure_report_row(const Positions& shape, const Positions& target_rest);

// "T targets (F failed, S skipped), N shapes, X s".
std::string summary_line(const BatchRecord& record);

// Writes the report atomically: .csv (a header and the rows, nothing else) or .json (the rows and
// the summary, written with nlohmann-json).
void write_report(const std::string& path, const BatchRecord& record);

}  // namespace sk::cli
