#include "array_input.hpp"

#include <cstring>

namespace py = pybind11;

namespace ilosa::python {

void value_error(const std::string& message) { throw py::value_error(message); }

MatrixInput::MatrixInput(py::handle object, const char* name, bool allow_vector) {
  if (object.is_none()) value_error(std::string(name) + ": expected an array, got None");
  try {
    // forcecast converts the dtype only; a float64 array keeps its memory order.
    array_ = py::array_t<double>::ensure(object);
  } catch (const py::error_already_set&) {
    array_ = py::array_t<double>();
  }
  if (!array_) {
    value_error(std::string(name) + ": expected a numeric array, got " +
                std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  const auto ndim = array_.ndim();
  if (ndim == 1 && allow_vector) {
    was_vector_ = true;
    rows_ = array_.shape(0);
    cols_ = 1;
  } else if (ndim == 2) {
    rows_ = array_.shape(0);
    cols_ = array_.shape(1);
  } else {
    value_error(std::string(name) + ": expected a 2-D array (one sample per row)" +
                (allow_vector ? " or a 1-D array" : "") + ", got " + std::to_string(ndim) +
                "-D with shape " + std::string(py::str(object.attr("shape"))));
  }
  const auto itemsize = static_cast<py::ssize_t>(sizeof(double));
  const bool fortran = ndim == 1 ? array_.strides(0) == itemsize
                                 : (array_.strides(0) == itemsize || rows_ <= 1) &&
                                       (array_.strides(1) == itemsize * rows_ || cols_ <= 1);
  if (fortran && array_.ptr() == object.ptr()) {
    data_ = array_.data();
    return;
  }
  // Not the caller's buffer as it is (another memory order, or numpy converted the dtype into
  // a temporary): one column-major copy that this object owns.
  owned_.resize(rows_, cols_);
  if (ndim == 1) {
    auto view = array_.unchecked<1>();
    for (Eigen::Index i = 0; i < rows_; ++i) owned_(i, 0) = view(i);
  } else {
    auto view = array_.unchecked<2>();
    for (Eigen::Index i = 0; i < rows_; ++i)
      for (Eigen::Index j = 0; j < cols_; ++j) owned_(i, j) = view(i, j);
  }
  data_ = owned_.data();
  array_ = py::array_t<double>();
}

Eigen::Map<const Eigen::MatrixXd> MatrixInput::matrix() const {
  return Eigen::Map<const Eigen::MatrixXd>(data_, rows_, cols_);
}

Eigen::VectorXd vector_input(py::handle object, const char* name, Eigen::Index size) {
  if (object.is_none()) value_error(std::string(name) + ": expected an array, got None");
  py::array_t<double> array;
  try {
    array = py::array_t<double>::ensure(object);
  } catch (const py::error_already_set&) {
  }
  if (!array) value_error(std::string(name) + ": expected a numeric 1-D array");
  if (array.ndim() > 1) {
    value_error(std::string(name) + ": expected a 1-D array, got shape " +
                std::string(py::str(object.attr("shape"))));
  }
  const Eigen::Index n = array.ndim() == 0 ? 1 : array.shape(0);
  if (size >= 0 && n != size) {
    value_error(std::string(name) + ": expected " + std::to_string(size) + " entries, got " +
                std::to_string(n));
  }
  Eigen::VectorXd out(n);
  if (array.ndim() == 0) {
    out(0) = *array.data();
  } else {
    auto view = array.unchecked<1>();
    for (Eigen::Index i = 0; i < n; ++i) out(i) = view(i);
  }
  return out;
}

Eigen::Map<const Eigen::VectorXd> point_input(py::handle object, const char* name,
                                              Eigen::Index size, Eigen::VectorXd& buffer) {
  if (py::array_t<double>::check_(object)) {
    const auto array = py::reinterpret_borrow<py::array_t<double>>(object);
    if (array.ndim() == 1 && array.shape(0) == size &&
        (array.strides(0) == static_cast<py::ssize_t>(sizeof(double)) || size <= 1)) {
      return Eigen::Map<const Eigen::VectorXd>(array.data(), size);
    }
  }
  buffer = vector_input(object, name, size);
  return Eigen::Map<const Eigen::VectorXd>(buffer.data(), size);
}

bool is_path(py::handle object) {
  return py::isinstance<py::str>(object) ||
         py::isinstance(object, py::module_::import("os").attr("PathLike"));
}

std::string path_argument(py::handle object, const char* name) {
  if (!is_path(object)) {
    value_error(std::string(name) + ": expected a path (str or os.PathLike), got " +
                std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  return py::module_::import("os").attr("fspath")(object).cast<std::string>();
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& matrix) {
  py::array_t<double> out({matrix.rows(), matrix.cols()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i)
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) view(i, j) = matrix(i, j);
  return out;
}

py::array_t<double> to_numpy(const Eigen::VectorXd& vector) {
  py::array_t<double> out(vector.size());
  if (vector.size() > 0)
    std::memcpy(out.mutable_data(), vector.data(), sizeof(double) * vector.size());
  return out;
}

}  // namespace ilosa::python
