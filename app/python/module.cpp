// sculptkit._core: the extension inside the sculptkit package, re-exported by sculptkit/__init__.py:
// the core's IO, Sculpt Transfer, Bandage and Relax for Python (numpy in, numpy out).
#include <pybind11/pybind11.h>

#include "app/python/bindings.h"
#include "core/base/error.h"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "Sculpt processing for character rigging (Pixar's Sculpt Transfer, Bandage and Relax).\n\n"
      "Positions are float64 numpy arrays of shape (n, 3), weights float64 arrays of shape (n,).\n"
      "Bad input (files, array dtype/shape/values, indices, option names and ranges) raises\n"
      "sculptkit.Error with the one-line message of sculptkit-cli; a keyword argument of the wrong\n"
      "Python type (power='2') raises TypeError.\n"
      "Solves release the GIL, so threads working on different objects run in parallel.";
  pybind11::register_exception<sk::Error>(m, "Error");
  sk::python::bind_settings(m);
  sk::python::bind_topology(m);
  sk::python::bind_document(m);
  sk::python::bind_pose(m);
  sk::python::bind_transfer(m);
  sk::python::bind_bandage(m);
  sk::python::bind_relax(m);
  sk::python::bind_report(m);
}
