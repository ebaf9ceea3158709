#include "app/python/arrays.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.h"

namespace sk::python {

namespace {

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d)
    text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// The value as a float64 array of `ndim` dimensions whose first extent is `rows` (and second 3).
py::array checked_float_array(const py::handle& value, py::ssize_t ndim, Eigen::Index rows,
                              const std::string& name) {
  const std::string expected =
      ndim == 2 ? "(" + std::to_string(rows) + ", 3)" : "(" + std::to_string(rows) + ",)";
  if (!py::isinstance<py::array>(value))
    throw Error(name, "expected a float64 numpy array of shape " + expected + ", got " +
                          std::string(py::str(value.get_type().attr("__name__"))));
  py::array array = py::reinterpret_borrow<py::array>(value);
  const std::string dtype = py::str(array.dtype());
  if (dtype != "float64") throw Error(name, "expected dtype float64, got " + dtype);
  const bool shape_ok = array.ndim() == ndim && array.shape(0) == rows &&
                        (ndim == 1 || array.shape(1) == 3);
  if (!shape_ok) throw Error(name, "expected shape " + expected + ", got " + shape_text(array));
  return array;
}

void check_finite(double v, py::ssize_t row, const std::string& name) {
  if (!std::isfinite(v)) throw Error(name, "row " + std::to_string(row) + " is not finite");
}

}  // namespace

Positions to_positions(const py::handle& value, Eigen::Index rows, const std::string& name) {
  const py::array array = checked_float_array(value, 2, rows, name);
  const auto in = array.unchecked<double, 2>();
  Positions out(rows, 3);
  for (py::ssize_t i = 0; i < in.shape(0); ++i)
    for (py::ssize_t k = 0; k < 3; ++k) {
      check_finite(in(i, k), i, name);
      out(i, k) = in(i, k);
    }
  return out;
}

VertexWeights to_weights(const py::handle& value, Eigen::Index rows, const std::string& name) {
  const py::array array = checked_float_array(value, 1, rows, name);
  const auto in = array.unchecked<double, 1>();
  VertexWeights out(rows);
  for (py::ssize_t i = 0; i < in.shape(0); ++i) {
    check_finite(in(i), i, name);
    out(i) = in(i);
  }
  return out;
}

std::vector<int> to_indices(const py::handle& value, const std::string& name) {
  const py::array array = py::array::ensure(value);  // null when not convertible
  if (!array || array.ndim() != 1 || (array.size() > 0 && array.dtype().kind() != 'i' &&
                                      array.dtype().kind() != 'u'))
    throw Error(name, "expected a one-dimensional array or sequence of integers");
  const auto as_int64 = py::array_t<long long, py::array::forcecast>::ensure(array);
  const auto in = as_int64.unchecked<1>();
  std::vector<int> out(static_cast<size_t>(in.shape(0)));
  for (py::ssize_t i = 0; i < in.shape(0); ++i) {
    if (in(i) < 0 || in(i) > std::numeric_limits<int>::max())
      throw Error(name, "index " + std::to_string(in(i)) + " at position " + std::to_string(i) +
                            " is out of range");
    out[static_cast<size_t>(i)] = static_cast<int>(in(i));
  }
  return out;
}

py::array_t<double> to_numpy(Positions&& positions) {
  auto* owned = new Positions(std::move(positions));
  py::capsule owner(owned, [](void* p) { delete static_cast<Positions*>(p); });
  const auto row_stride = static_cast<py::ssize_t>(3 * sizeof(double));
  return py::array_t<double>({static_cast<py::ssize_t>(owned->rows()), py::ssize_t{3}},
                             {row_stride, static_cast<py::ssize_t>(sizeof(double))},
                             owned->data(), owner);
}

py::array_t<double> copy_to_numpy(const Positions& positions) { return to_numpy(Positions(positions)); }

py::array_t<int> copy_to_numpy(const std::vector<int>& values) {
  py::array_t<int> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace sk::python
