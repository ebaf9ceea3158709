// A sculpt's shape as the rows where it differs from the rest, bit for bit: sorted row indices
// and those rows' double positions. Every reader and writer of a sculpt goes through it.
//
// Why rows of doubles, not float deltas: a sculpt given as OBJ positions or read into world space
// from a transformed glTF instance is a double that a float delta from the rest cannot always
// reproduce, so float deltas would change documents that round-trip exactly today. Facial shapes
// leave most of the face at rest, so the moved rows alone already cost a fraction of a dense copy.
//
// Rows compare by their bits, so a -0.0 against a rest's 0.0 or a NaN payload is kept as given.
#pragma once
#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"

namespace sk {

class SculptShape {
 public:
  SculptShape() = default;
  // Inputs: the rest and the full shape (same row count).
  SculptShape(const Positions& rest, const Positions& full) { set(rest, full); }

  // Replaces the shape with `full` (rows = rest.rows()).
  void set(const Positions& rest, const Positions& full);
  // The full shape, a dense copy: the rest with the moved rows put back.
  Positions positions(const Positions& rest) const;
  // Sets rows[k] to values.row(k), rows ascending; a row set back to its rest bits is dropped.
  void set_rows(const Positions& rest, std::span<const int> rows, const Positions& values);
  // Keeps the shape when the rest it is stored against becomes `new_rest` (same row count).
  void rebase(const Positions& old_rest, const Positions& new_rest);

  int vertex_count() const { return vertex_count_; }
  // The rows that differ from the rest, ascending, and their positions (row k of moved_rows()[k]).
  const std::vector<int>& moved_rows() const { return moved_rows_; }
  const Positions& moved_positions() const { return moved_positions_; }
  // Heap bytes the shape holds.
  std::size_t bytes() const;

 private:
  int vertex_count_ = 0;
  std::vector<int> moved_rows_;
  Positions moved_positions_;
};

// True when the rows' bits are the same.
inline bool same_row_bits(const Positions& a, int row_a, const Positions& b, int row_b) {
  return std::memcmp(a.row(row_a).data(), b.row(row_b).data(), 3 * sizeof(double)) == 0;
}

}  // namespace sk
