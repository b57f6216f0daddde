#pragma once
// What the binding files share: the numpy views of the library's buffers, the exception and warning
// classes, and the registration function of each file (module.cpp calls them in order).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::python {

namespace py = pybind11;

/// A read-only float64 array over `data` (shape and strides in elements, not bytes) that keeps
/// `owner` alive: the array may outlive the Python object it came from. No copy is made.
py::array View(std::shared_ptr<const void> owner, const double* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides_in_elements);

/// The same for bytes (contact flags), viewed as numpy bool (1 = true, as the library stores them).
py::array BoolView(std::shared_ptr<const void> owner, const std::uint8_t* data, std::size_t n);

/// A 4x4 homogeneous matrix (a copy) of a pose, and a pose of an array-like 4x4 (ValueError when it is not one).
py::array PoseMatrix(const RigidTransform& X);
RigidTransform PoseOf(const py::handle& matrix, const char* what);

/// zmpkit.Model: a loaded model, shared with the trials that use it.
struct ModelHandle {
  std::shared_ptr<const RobotModel> model;
};

/// zmpkit.Trial: an imported trial with its report and what the import said.
struct TrialHandle {
  std::shared_ptr<const ImportedTrial> imported;
  std::string path;  ///< as the user named it, for the analysis' diagnostics
  std::vector<Diagnostic> diagnostics;
};

/// zmpkit.Analysis: an analysis, shared with the arrays viewing its series.
struct AnalysisHandle {
  std::shared_ptr<const ZmpAnalysis> analysis;
  std::vector<Diagnostic> diagnostics;
  std::string metrics_json;  ///< metrics.json's text, made on first use
  /// The trial it analysed (Fig.1 draws its robot in 3-D) and its path as the user named it.
  std::shared_ptr<const ImportedTrial> trial;
  std::string trial_path;
};

/// zmpkit.ZmpkitError and zmpkit.ZmpkitWarning, made in module.cpp.
py::handle ErrorType();
py::handle WarningType();

/// Raises ZmpkitError(`what` + every diagnostic's line) with `.diagnostics` = the list.
[[noreturn]] void RaiseWithDiagnostics(const std::string& what, const std::vector<Diagnostic>& diagnostics);
/// Sends each warning of `diagnostics` to Python's warnings (ZmpkitWarning); notes are left to the result's list.
void EmitWarnings(const std::vector<Diagnostic>& diagnostics);

void RegisterDiagnostics(py::module_& m);
void RegisterModel(py::module_& m);
void RegisterTrial(py::module_& m);
void RegisterAnalysis(py::module_& m);
void RegisterFigures(py::module_& m);
void RegisterReport(py::module_& m);

}  // namespace zmpkit::python
