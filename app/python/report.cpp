// The batch transfer report of sculptkit-cli transfer for sculptkit.farm: written by the CLI's
// own code (app/common/transfer_report), so both front ends write the same file.
#include <pybind11/stl.h>

#include "app/common/transfer_report.h"
#include "app/python/bindings.h"

namespace sk::python {

namespace {

cli::BatchRecord to_record(const std::vector<py::dict>& rows, const py::dict& summary) {
  cli::BatchRecord record;
  for (const py::dict& r : rows) {
    cli::ReportRow row;
    row.target = r["target"].cast<std::string>();
    row.shape = r["shape"].cast<std::string>();
    row.max = r["max_displacement"].cast<double>();
    row.rms = r["rms_displacement"].cast<double>();
    row.degenerate_target_faces = r["degenerate_target_faces"].cast<int>();
    row.degenerate_source_faces = r["degenerate_source_faces"].cast<int>();
    row.held_vertices = r["held_vertices"].cast<int>();
    row.factor_seconds = r["factor_seconds"].cast<double>();
    row.seconds = r["seconds"].cast<double>();
    record.rows.push_back(std::move(row));
  }
  record.targets = summary["targets"].cast<int>();
  record.failed = summary["failed"].cast<int>();
  record.skipped = summary["skipped"].cast<int>();
  record.shapes = summary["shapes"].cast<int>();
  record.seconds = summary["seconds"].cast<double>();
  return record;
}

}  // namespace

void bind_report(py::module_& m) {
  m.def("write_transfer_report",
        [](const std::string& path, const std::vector<py::dict>& rows, const py::dict& summary) {
          const cli::BatchRecord record = to_record(rows, summary);
          py::gil_scoped_release unlocked;
          cli::write_report(path, record);
        },
        py::arg("path"), py::arg("rows"), py::arg("summary"),
        "write_transfer_report(path, rows, summary)\n\nWrites a .csv or .json report exactly as "
        "sculptkit-cli transfer --report does (atomically). rows: dicts with the report's columns "
        "(target, shape, max_displacement, rms_displacement, degenerate_target_faces, "
        "degenerate_source_faces, held_vertices, factor_seconds, seconds); summary: dict with "
        "targets, failed, skipped, shapes, seconds.");
  m.def("transfer_summary",
        [](const py::dict& summary) { return cli::summary_line(to_record({}, summary)); },
        py::arg("summary"),
        "transfer_summary(summary) -> str\n\nThe CLI's summary line: 'T targets (F failed, S "
        "skipped), N shapes, X s'.");
}

}  // namespace sk::python
