// The `zmpkit._zmpkit` extension: pybind11 bindings over zmpkit::core, one file per area
// (model.cpp, trial.cpp, analysis.cpp, figures.cpp, report.cpp). The `zmpkit` package (python/zmpkit/__init__.py) re-exports it.

#include "bindings.h"

namespace zmpkit::python {
namespace {
// Made once at import and never freed: the interpreter may finalize the module before statics die.
PyObject* g_error = nullptr;
PyObject* g_warning = nullptr;
}  // namespace

py::handle ErrorType() { return g_error; }
py::handle WarningType() { return g_warning; }

}  // namespace zmpkit::python

PYBIND11_MODULE(_zmpkit, m) {
  namespace zp = zmpkit::python;
  m.doc() = "zmpkit's library from Python: robot models, trials, the ZMP analysis (see docs/python.md).";
  zp::g_error = PyErr_NewExceptionWithDoc(
      "zmpkit.ZmpkitError",
      "An input zmpkit cannot read or analyse. `diagnostics` holds every Diagnostic reported (errors, warnings "
      "and notes), each with path, line, column, severity and message.",
      PyExc_Exception, nullptr);
  zp::g_warning = PyErr_NewExceptionWithDoc(
      "zmpkit.ZmpkitWarning", "A warning zmpkit reported about an input (`path:line:column: warning: message`).",
      PyExc_UserWarning, nullptr);
  m.add_object("ZmpkitError", zp::py::handle(zp::g_error));
  m.add_object("ZmpkitWarning", zp::py::handle(zp::g_warning));
  zp::RegisterDiagnostics(m);
  zp::RegisterModel(m);
  zp::RegisterTrial(m);
  zp::RegisterAnalysis(m);
  zp::RegisterFigures(m);
  zp::RegisterReport(m);
}
