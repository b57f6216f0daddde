// Diagnostics in Python: each one a `Diagnostic` (path, line, column, severity, channel, message);
// errors raise ZmpkitError carrying all of them, warnings go to Python's `warnings`.

#include <pybind11/stl.h>

#include "bindings.h"

namespace zmpkit::python {

void RaiseWithDiagnostics(const std::string& what, const std::vector<Diagnostic>& diagnostics) {
  std::string message = what;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == Severity::kError) message += "\n" + Format(d);
  }
  py::object error = py::reinterpret_borrow<py::object>(ErrorType())(message);
  error.attr("diagnostics") = py::cast(diagnostics);
  PyErr_SetObject(ErrorType().ptr(), error.ptr());
  throw py::error_already_set();
}

void EmitWarnings(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Severity::kWarning) continue;
    // -1: the user made warnings errors (warnings.simplefilter("error")); that exception propagates.
    if (PyErr_WarnEx(WarningType().ptr(), Format(d).c_str(), 2) != 0) throw py::error_already_set();
  }
}

void RegisterDiagnostics(py::module_& m) {
  py::class_<Diagnostic>(m, "Diagnostic",
                         "One problem or remark about an input, as zmpkit reports it: where (path, line, column; 0 "
                         "when not known) and what.")
      .def_property_readonly("severity", [](const Diagnostic& d) { return std::string(ToString(d.severity)); },
                             "\"note\", \"warning\" or \"error\"")
      .def_readonly("path", &Diagnostic::path, "The file, as named")
      .def_readonly("line", &Diagnostic::line, "1-based line, 0 when the whole file is meant")
      .def_readonly("column", &Diagnostic::column, "1-based column, 0 when the whole line is meant")
      .def_readonly("channel", &Diagnostic::channel, "The channel, joint or link concerned, or \"\"")
      .def_readonly("message", &Diagnostic::message, "What is wrong, the value seen, what was expected")
      .def("__str__", [](const Diagnostic& d) { return Format(d); }, "`path:line:column: severity: message`")
      .def("__repr__", [](const Diagnostic& d) { return "<zmpkit.Diagnostic " + Format(d) + ">"; });
}

}  // namespace zmpkit::python
