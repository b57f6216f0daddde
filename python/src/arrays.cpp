// Numpy views of library buffers. The capsule owns a shared_ptr to whatever holds the buffer, so
// an array handed to Python keeps the analysis (or trial) alive after its Python object is gone.

#include "bindings.h"

namespace zmpkit::python {
namespace {

py::capsule Keeper(std::shared_ptr<const void> owner) {
  auto* held = new std::shared_ptr<const void>(std::move(owner));
  return py::capsule(held, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
}

py::array ReadOnly(py::array array) {
  array.attr("flags").attr("writeable") = false;
  return array;
}

}  // namespace

py::array View(std::shared_ptr<const void> owner, const double* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides_in_elements) {
  std::vector<py::ssize_t> strides;
  for (py::ssize_t s : strides_in_elements) strides.push_back(s * static_cast<py::ssize_t>(sizeof(double)));
  // An empty buffer may have no address; numpy then gets an array of its own (nothing to share).
  if (data == nullptr) return ReadOnly(py::array(py::dtype::of<double>(), shape, strides));
  return ReadOnly(py::array(py::dtype::of<double>(), shape, strides, data, Keeper(std::move(owner))));
}

py::array BoolView(std::shared_ptr<const void> owner, const std::uint8_t* data, std::size_t n) {
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n)};
  if (data == nullptr) return ReadOnly(py::array(py::dtype("bool"), shape, {}));
  return ReadOnly(py::array(py::dtype("bool"), shape, {static_cast<py::ssize_t>(1)}, data, Keeper(std::move(owner))));
}

py::array PoseMatrix(const RigidTransform& X) {
  py::array_t<double> m({4, 4});
  auto out = m.mutable_unchecked<2>();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out(i, j) = i < 3 ? (j < 3 ? X.R(i, j) : X.p(i)) : (j < 3 ? 0.0 : 1.0);
  }
  return m;
}

RigidTransform PoseOf(const py::handle& matrix, const char* what) {
  const auto m = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(matrix);
  if (!m || m.ndim() != 2 || m.shape(0) != 4 || m.shape(1) != 4) {
    throw py::value_error(std::string(what) + ": expected a 4x4 homogeneous matrix");
  }
  const auto v = m.unchecked<2>();
  RigidTransform X;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) X.R(i, j) = v(i, j);
    X.p(i) = v(i, 3);
  }
  return X;
}

}  // namespace zmpkit::python
