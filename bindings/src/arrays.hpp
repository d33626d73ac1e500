// Conversion between numpy arrays and hapf's row-major Eigen types. No algorithms.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/memory.hpp"
#include "hapf/path_metrics.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>
#include <utility>

namespace hapf::py_bind {

namespace py = pybind11;

/// A read-only occupancy borrowed from numpy: the array is kept alive while the view is used.
struct BorrowedOccupancy {
  py::array array;  ///< The array the view reads (the caller's own when it was C-contiguous).
  /// Zero-copy Eigen view of `array`.
  Eigen::Map<const OccupancyArray> view() const {
    return {static_cast<const std::uint8_t*>(array.data()), array.shape(0), array.shape(1)};
  }
};

/// Shape as Python prints it, for messages.
inline std::string shape_string(const py::array& a) {
  py::tuple shape(a.ndim());
  for (py::ssize_t i = 0; i < a.ndim(); ++i) shape[static_cast<size_t>(i)] = a.shape(i);
  return py::str(shape);
}

/// Converts anything array-like to an ndarray, raising TypeError if numpy cannot.
inline py::array as_ndarray(const py::handle& obj, const char* name) {
  if (py::isinstance<py::array>(obj)) return py::reinterpret_borrow<py::array>(obj);
  try {
    return py::module_::import("numpy").attr("asarray")(obj);
  } catch (py::error_already_set&) {
    throw py::type_error(std::string(name) + " must be array-like");
  }
}

/// Checks that `a` is 2-D and not empty, raising ValueError naming `name`.
inline void require_2d(const py::array& a, const char* name) {
  if (a.ndim() != 2) {
    throw py::value_error(std::string(name) + " must be a 2-D array, got shape " + shape_string(a));
  }
  if (a.shape(0) == 0 || a.shape(1) == 0) {
    throw py::value_error(std::string(name) + " must not be empty, got shape " + shape_string(a));
  }
}

/// Borrows a bool or uint8 occupancy (nonzero = obstacle); copies only when it is not C-contiguous.
inline BorrowedOccupancy borrow_occupancy(const py::handle& obj, const char* name = "occupancy") {
  py::array a = as_ndarray(obj, name);
  const char kind = a.dtype().kind();
  // numpy's bool is one byte holding 0 or 1, so it reads as uint8 with no conversion.
  if (!((kind == 'b' || kind == 'u') && a.itemsize() == 1)) {
    throw py::type_error(std::string(name) + " must be a bool or uint8 array, got dtype " +
                         std::string(py::str(a.dtype())) + " (convert it with .astype(bool))");
  }
  require_2d(a, name);
  if (!(a.flags() & py::array::c_style)) {
    a = py::module_::import("numpy").attr("ascontiguousarray")(a);
  }
  return {std::move(a)};
}

/// A read-only float64 field borrowed from numpy: the array is kept alive while the view is used.
struct BorrowedField {
  py::array array;  ///< The array the view reads (the caller's own when float64 and C-contiguous).
  /// Zero-copy Eigen view of `array`.
  FieldMap view() const {
    return {static_cast<const double*>(array.data()), array.shape(0), array.shape(1)};
  }
};

/// Raises TypeError naming `name` unless `a` holds real numbers (float or integer).
inline void require_real(const py::array& a, const char* name) {
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(name) + " must be a real-valued array, got dtype " +
                         std::string(py::str(a.dtype())));
  }
}

/// Borrows a 2-D real-valued field; float64 C-contiguous is read in place, other layouts or real dtypes are converted.
inline BorrowedField borrow_field(const py::handle& obj, const char* name) {
  py::array a = as_ndarray(obj, name);
  require_real(a, name);
  require_2d(a, name);
  if (!(a.dtype().is(py::dtype::of<double>()) && (a.flags() & py::array::c_style))) {
    a = py::module_::import("numpy").attr("ascontiguousarray")(a, py::arg("dtype") = "float64");
  }
  return {std::move(a)};
}

/// Raises ValueError unless two borrowed arrays have the same shape.
inline void require_same_shape(const py::array& a, const char* a_name, const py::array& b,
                               const char* b_name) {
  if (a.shape(0) != b.shape(0) || a.shape(1) != b.shape(1)) {
    throw py::value_error(std::string(b_name) + " shape " + shape_string(b) + " differs from " +
                          a_name + " shape " + shape_string(a));
  }
}

/// Copies an (N, 2) real array of (row, col) points into a path.
inline PathArray to_path(const py::handle& obj, const char* name) {
  py::array a = as_ndarray(obj, name);
  require_real(a, name);
  if (a.ndim() != 2 || a.shape(1) != 2) {
    throw py::value_error(std::string(name) + " must have shape (N, 2), got " + shape_string(a));
  }
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  PathArray path(a.shape(0), 2);
  std::copy(d.data(), d.data() + d.size(), path.data());
  return path;
}

/// A read-only numpy view of any row-major Eigen matrix, owned by `owner` (no copy).
template <typename Matrix>
py::array matrix_view(const Matrix& m, py::handle owner) {
  using Scalar = typename Matrix::Scalar;
  py::array_t<Scalar> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())},
                        m.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(a);
}

/// A read-only numpy view of `field`, owned by `owner` (no copy).
inline py::array field_view(const FieldArray& field, py::handle owner) {
  return matrix_view(field, owner);
}

/// A read-only numpy bool view of a 0/1 occupancy, owned by `owner` (no copy).
inline py::array occupancy_view(const OccupancyArray& occupancy, py::handle owner) {
  py::array a(py::dtype("bool"), {occupancy.rows(), occupancy.cols()}, occupancy.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A rows x cols output buffer for numpy (contents undefined), from the core's pool of released ones (field_pool.hpp).
inline std::unique_ptr<FieldArray> pooled_output(Index rows, Index cols) {
  return std::make_unique<FieldArray>(pooled_field(rows, cols));
}

/// Hands a field to numpy without a copy: the array owns the Eigen storage, which goes
/// back to the field pool when numpy releases it.
inline py::array to_numpy(std::unique_ptr<FieldArray> field) {
  FieldArray* owned = field.release();
  py::capsule release(owned, [](void* p) {
    auto* buffer = static_cast<FieldArray*>(p);
    recycle_field(*buffer);
    delete buffer;
  });
  return py::array_t<double>({owned->rows(), owned->cols()}, owned->data(), release);
}

/// Hands any row-major Eigen array to numpy without a copy (as dtype `dtype`, default its own): numpy owns it from then on.
template <typename Array>
py::array to_numpy_owned(Array&& array, const py::dtype& dtype = py::dtype::of<typename std::decay_t<Array>::Scalar>()) {
  using Owned = std::decay_t<Array>;
  auto* owned = new Owned(std::forward<Array>(array));
  py::capsule release(owned, [](void* p) { delete static_cast<Owned*>(p); });
  return py::array(dtype, {owned->rows(), owned->cols()}, owned->data(), release);
}

/// Reads a (row, col) pair of integers, raising TypeError naming `name` otherwise.
inline Cell to_cell(const py::handle& obj, const char* name) {
  const auto fail = [name]() {
    return py::type_error(std::string(name) + " must be a (row, col) pair of integers");
  };
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj)) throw fail();
  const auto seq = py::reinterpret_borrow<py::sequence>(obj);
  if (seq.size() != 2) throw fail();
  Cell cell;
  Index* parts[2] = {&cell.row, &cell.col};
  for (size_t i = 0; i < 2; ++i) {
    py::object item = seq[i];
    // bool is an int in Python, but a cell index given as True is a bug.
    if (py::isinstance<py::bool_>(item) || !PyIndex_Check(item.ptr())) throw fail();
    const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(item.ptr()));
    if (!index) throw py::error_already_set();
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow != 0) {
      throw py::index_error(std::string(name) + " index is out of range: " +
                            std::string(py::str(item)));
    }
    *parts[i] = static_cast<Index>(v);
  }
  return cell;
}

/// A cell as a Python (row, col) tuple.
inline py::tuple to_tuple(const Cell& cell) { return py::make_tuple(cell.row, cell.col); }

/// The repr of path metrics, shared by every result that carries them (bind_path_metrics.cpp).
std::string repr(const PathMetrics& m);

/// Python's repr of a float, for __repr__ strings.
inline std::string float_repr(double x) { return py::repr(py::float_(x)); }

/// Items as an (N, columns) float64 array: `fill(item, row)` writes an item's `columns`
/// values into its row.
template <typename T, typename Fill>
py::array_t<double> rows_array(const std::vector<T>& items, py::ssize_t columns, Fill fill) {
  py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(items.size()), columns});
  double* row = out.mutable_data();
  for (const T& item : items) {
    fill(item, row);
    row += columns;
  }
  return out;
}

}  // namespace hapf::py_bind
