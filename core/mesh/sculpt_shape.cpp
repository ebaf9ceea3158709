#include "core/mesh/sculpt_shape.h"

#include "core/base/error.h"

namespace sk {

namespace {

void check_rows(const Positions& rest, Eigen::Index rows, const char* what) {
  if (rows != rest.rows())
    throw Error("sculpt", std::string(what) + " has " + std::to_string(rows) + " rows, the rest " +
                              std::to_string(rest.rows()));
}

}  // namespace

void SculptShape::set(const Positions& rest, const Positions& full) {
  check_rows(rest, full.rows(), "the shape");
  vertex_count_ = static_cast<int>(rest.rows());
  moved_rows_.clear();
  for (int v = 0; v < vertex_count_; ++v)
    if (!same_row_bits(full, v, rest, v)) moved_rows_.push_back(v);
  moved_rows_.shrink_to_fit();
  moved_positions_.resize(static_cast<Eigen::Index>(moved_rows_.size()), 3);
  for (size_t k = 0; k < moved_rows_.size(); ++k) moved_positions_.row(static_cast<Eigen::Index>(k)) = full.row(moved_rows_[k]);
}

Positions SculptShape::positions(const Positions& rest) const {
  check_rows(rest, vertex_count_, "the sculpt");
  Positions full = rest;
  for (size_t k = 0; k < moved_rows_.size(); ++k) full.row(moved_rows_[k]) = moved_positions_.row(static_cast<Eigen::Index>(k));
  return full;
}

void SculptShape::set_rows(const Positions& rest, std::span<const int> rows, const Positions& values) {
  check_rows(rest, vertex_count_, "the sculpt");
  std::vector<int> merged_rows;
  std::vector<Eigen::Index> from;  // per merged row: k ≥ 0 a kept row k, −1 − k the update k
  size_t kept = 0;
  for (size_t k = 0; k <= rows.size(); ++k) {
    const int until = k < rows.size() ? rows[k] : vertex_count_;
    for (; kept < moved_rows_.size() && moved_rows_[kept] < until; ++kept) {
      merged_rows.push_back(moved_rows_[kept]);
      from.push_back(static_cast<Eigen::Index>(kept));
    }
    if (k == rows.size()) break;
    if (kept < moved_rows_.size() && moved_rows_[kept] == until) ++kept;
    if (same_row_bits(values, static_cast<int>(k), rest, until)) continue;
    merged_rows.push_back(until);
    from.push_back(-1 - static_cast<Eigen::Index>(k));
  }
  Positions merged(static_cast<Eigen::Index>(merged_rows.size()), 3);
  for (size_t m = 0; m < merged_rows.size(); ++m) {
    if (from[m] >= 0) merged.row(static_cast<Eigen::Index>(m)) = moved_positions_.row(from[m]);
    else merged.row(static_cast<Eigen::Index>(m)) = values.row(-1 - from[m]);
  }
  moved_rows_ = std::move(merged_rows);
  moved_positions_ = std::move(merged);
}

void SculptShape::rebase(const Positions& old_rest, const Positions& new_rest) {
  set(new_rest, positions(old_rest));
}

std::size_t SculptShape::bytes() const {
  return moved_rows_.capacity() * sizeof(int) + static_cast<std::size_t>(moved_positions_.size()) * sizeof(double);
}

}  // namespace sk
