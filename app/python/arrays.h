// Conversions between numpy arrays and the core's matrices, validated so that a bad argument is
// one sculptkit.Error line ("<argument>: <problem>") instead of a crash or a silent cast.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"

namespace sk::python {

namespace py = pybind11;

// Inputs: a float64 numpy array of shape (rows, 3) with finite values. Output: a copy.
// Throws sk::Error(name, …) for another type, dtype or shape, or a non-finite value.
Positions to_positions(const py::handle& value, Eigen::Index rows, const std::string& name);

// Inputs: a float64 numpy array of shape (rows,) with finite values. Output: a copy.
VertexWeights to_weights(const py::handle& value, Eigen::Index rows, const std::string& name);

// Inputs: a one-dimensional integer numpy array or sequence. Output: its values as int.
std::vector<int> to_indices(const py::handle& value, const std::string& name);

// The matrix as a float64 (n, 3) array that owns it (no copy).
py::array_t<double> to_numpy(Positions&& positions);
// A float64 (n, 3) copy.
py::array_t<double> copy_to_numpy(const Positions& positions);
// An int32 copy.
py::array_t<int> copy_to_numpy(const std::vector<int>& values);

}  // namespace sk::python
