#pragma once
// numpy arrays (or anything numpy can turn into one) as Eigen inputs, with the error a
// scikit-learn user expects: a ValueError naming the argument, never a TypeError from the
// binding layer.
//
// The C++ core takes column-major N × D matrices. A float64 Fortran-ordered array is mapped
// without a copy; any other array (C order, another dtype, a list, a strided view) is converted
// once, since Eigen cannot view a row-major buffer as a column-major matrix.
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

namespace ilosa::python {

/// Throws pybind11::value_error with the message (turned into Python's ValueError).
[[noreturn]] void value_error(const std::string& message);

/// A 2-D input (or, with `allow_vector`, a 1-D one read as one column: scikit-learn's `y`).
class MatrixInput {
 public:
  MatrixInput(pybind11::handle object, const char* name, bool allow_vector = false);
  Eigen::Map<const Eigen::MatrixXd> matrix() const;
  /// Whether the argument was 1-D.
  bool was_vector() const { return was_vector_; }
  /// Whether the data were mapped in place (no copy).
  bool mapped() const { return owned_.size() == 0 && rows_ * cols_ > 0; }

 private:
  pybind11::array_t<double> array_;  // keeps the mapped buffer alive
  Eigen::MatrixXd owned_;
  const double* data_ = nullptr;
  Eigen::Index rows_ = 0, cols_ = 0;
  bool was_vector_ = false;
};

/// A 1-D input of `size` entries (size < 0: any); a scalar counts as one entry if size is 1.
Eigen::VectorXd vector_input(pybind11::handle object, const char* name, Eigen::Index size = -1);

/// A new numpy array holding a copy of the matrix (C order, as numpy users expect).
pybind11::array_t<double> to_numpy(const Eigen::MatrixXd& matrix);
pybind11::array_t<double> to_numpy(const Eigen::VectorXd& vector);

}  // namespace ilosa::python

namespace ilosa::python {

/// The control-step path: a contiguous float64 1-D array of `size` entries is mapped in place;
/// anything else is converted into `buffer` (with vector_input's errors).
Eigen::Map<const Eigen::VectorXd> point_input(pybind11::handle object, const char* name,
                                              Eigen::Index size, Eigen::VectorXd& buffer);

}  // namespace ilosa::python

namespace ilosa::python {

/// Whether `object` is a file-system path: a str or an os.PathLike such as pathlib.Path.
bool is_path(pybind11::handle object);
/// os.fspath(object); a ValueError naming `name` for anything that is not a path.
std::string path_argument(pybind11::handle object, const char* name);

}  // namespace ilosa::python
