// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// numpy arrays in and out: shapes and dtypes checked with a clear error, any
// strides read in place (no copy of a Fortran-ordered or sliced array), the
// result a new C-ordered array of the input's precision.

#ifndef SMF_PYTHON_ARRAYS_H
#define SMF_PYTHON_ARRAYS_H

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace smf_python {

namespace py = pybind11;

/// `object` as a numpy array; anything else (a list) as numpy makes it.
inline py::array as_array(const py::handle& object)
{
  if(py::isinstance<py::array>(object))
    return py::reinterpret_borrow<py::array>(object);
  return py::array::ensure(object);
}

inline std::string shape_text(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t d = 0; d < a.ndim(); ++d)
    s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// Throws ValueError unless `a` has `ndim` dimensions and, if `columns` > 0, that many columns.
inline void check_shape(const py::array& a, const char* what, py::ssize_t ndim, py::ssize_t columns,
                        const char* expected)
{
  if(a.ndim() != ndim || (columns > 0 && a.shape(1) != columns))
    throw py::value_error(std::string(what) + " must be an array of shape " + expected + ", not " + shape_text(a));
}

/// Coordinates: an (n, dims) array of float64 or float32 (a list becomes float64).
struct Coordinates
{
  py::array array;
  bool single = false;  // float32
  std::size_t size() const { return std::size_t(array.shape(0)); }
};

inline Coordinates coordinates(const py::handle& object, const char* what, py::ssize_t dims, const char* expected)
{
  py::array a = as_array(object);
  if(a.dtype().kind() != 'f')
  {
    if(py::isinstance<py::array>(object))
      throw py::type_error(std::string(what) + " must be float64 or float32, not " +
                           std::string(py::str(a.dtype())));
    a = py::array_t<double>::ensure(a);
  }
  Coordinates c;
  c.single = a.dtype().is(py::dtype::of<float>());
  c.array = c.single ? py::array(a) : py::array(py::array_t<double>::ensure(a));  // float16, longdouble: float64
  if(!c.array)
    throw py::error_already_set();
  check_shape(c.array, what, 2, dims, expected);
  return c;
}

/// Calls `f(i, j, x)` for every coordinate x of row i, column j of `c`, read as double.
template <typename F>
void for_each_coordinate(const Coordinates& c, const F& f)
{
  auto read = [&](auto view) {
    for(py::ssize_t i = 0; i < view.shape(0); ++i)
      for(py::ssize_t j = 0; j < view.shape(1); ++j)
        f(std::size_t(i), std::size_t(j), double(view(i, j)));
  };
  if(c.single)
    read(py::array_t<float>(c.array).unchecked<2>());
  else
    read(py::array_t<double>(c.array).unchecked<2>());
}

/// The result: a new C-ordered copy of `c` in its precision, and a writer of rows into it that needs no GIL.
class Result_coordinates
{
public:
  explicit Result_coordinates(const Coordinates& c)
    : single_(c.single),
      array_(c.single ? py::array(py::array_t<float>({c.array.shape(0), c.array.shape(1)}))
                      : py::array(py::array_t<double>({c.array.shape(0), c.array.shape(1)}))),
      data_(array_.mutable_data()), columns_(std::size_t(c.array.shape(1)))
  {
    for_each_coordinate(c, [&](std::size_t i, std::size_t j, double x) { set(i, j, x); });
  }

  /// Coordinate j of row i; a float32 result is the double rounded, as a float PLY is written.
  void set(std::size_t i, std::size_t j, double x)
  {
    if(single_)
      static_cast<float*>(data_)[i * columns_ + j] = float(x);
    else
      static_cast<double*>(data_)[i * columns_ + j] = x;
  }

  py::array array() const { return array_; }

private:
  bool single_;
  py::array array_;
  void* data_;
  std::size_t columns_;
};

/// Calls `f(view)` with an unchecked 2D view of the integer array `a` in its own dtype (no copy).
/// \throws TypeError unless `a` holds integers
template <typename F>
void with_index_view(const py::array& a, const char* what, const F& f)
{
  const char kind = a.dtype().kind();
  const py::ssize_t size = a.dtype().itemsize();
  auto as = [&](auto zero) { f(py::array_t<decltype(zero)>(a).template unchecked<2>()); };
  if(kind == 'i' && size == 1) as(std::int8_t());
  else if(kind == 'i' && size == 2) as(std::int16_t());
  else if(kind == 'i' && size == 4) as(std::int32_t());
  else if(kind == 'i' && size == 8) as(std::int64_t());
  else if(kind == 'u' && size == 1) as(std::uint8_t());
  else if(kind == 'u' && size == 2) as(std::uint16_t());
  else if(kind == 'u' && size == 4) as(std::uint32_t());
  else if(kind == 'u' && size == 8) as(std::uint64_t());
  else
    throw py::type_error(std::string(what) + " must hold integers, not " + std::string(py::str(a.dtype())));
}

/// Indices: an (m, columns) integer array, every entry in [0, n).
/// Calls `f(i, j, index)` for each entry.
template <typename F>
void for_each_index(const py::handle& object, const char* what, py::ssize_t columns, const char* expected,
                    std::size_t n, const F& f)
{
  const py::array a = as_array(object);
  if(a.size() == 0 && a.ndim() == 1)  // [] : no rows
    return;
  check_shape(a, what, 2, columns, expected);
  with_index_view(a, what, [&](auto view) {
    for(py::ssize_t i = 0; i < view.shape(0); ++i)
      for(py::ssize_t j = 0; j < view.shape(1); ++j)
      {
        const auto v = view(i, j);
        if(v < 0 || std::uint64_t(v) >= std::uint64_t(n))
          throw py::value_error(std::string(what) + "[" + std::to_string(i) + ", " + std::to_string(j) +
                                "] = " + std::to_string(v) + " is not a vertex index in [0, " +
                                std::to_string(n) + ")");
        f(std::size_t(i), std::size_t(j), std::size_t(v));
      }
  });
}

/// A per-vertex array of n values: a boolean mask (`constrained`) or numbers (`rigidity`), as doubles.
template <typename F>
void for_each_vertex_value(const py::handle& object, const char* what, std::size_t n, const F& f)
{
  const py::array a = as_array(object);
  if(a.ndim() != 1 || std::size_t(a.shape(0)) != n)
    throw py::value_error(std::string(what) + " must be an array of shape (" + std::to_string(n) +
                          ",), one value a vertex, not " + shape_text(a));
  const py::array_t<double> d = py::array_t<double>::ensure(a);
  if(!d)
    throw py::type_error(std::string(what) + " must hold numbers, not " + std::string(py::str(a.dtype())));
  const auto view = d.unchecked<1>();
  for(py::ssize_t i = 0; i < view.shape(0); ++i)
    f(std::size_t(i), view(i));
}

} // namespace smf_python

#endif // SMF_PYTHON_ARRAYS_H
