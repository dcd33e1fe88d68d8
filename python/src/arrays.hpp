// SPDX-License-Identifier: GPL-3.0-or-later
// NumPy arrays to and from the library's value types. Outputs take over the library's vectors
// (no copy): the array's owner is the moved vector.
#pragma once
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::python {

namespace nb = nanobind;

// (N, 2) points in, as the Python layer hands them (C-contiguous float64).
using PointsIn = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;

template <class Scalar, std::size_t Columns>
using ArrayOut = nb::ndarray<nb::numpy, Scalar, nb::shape<-1, Columns>>;

// Rows of `Columns` scalars each (Vec2, Vec3, Tri); the vector moves into the array's owner.
template <class Scalar, std::size_t Columns, class Row>
ArrayOut<Scalar, Columns> to_numpy(std::vector<Row>&& rows) {
  static_assert(sizeof(Row) == Columns * sizeof(Scalar), "a row must be Columns packed scalars");
  auto owned = std::make_unique<std::vector<Row>>(std::move(rows));
  const std::size_t n = owned->size();
  auto* data = reinterpret_cast<Scalar*>(owned->data());
  nb::capsule owner(owned.get(),
                    [](void* p) noexcept { delete static_cast<std::vector<Row>*>(p); });
  owned.release();
  return ArrayOut<Scalar, Columns>(data, {n, Columns}, owner);
}

// A view of rows that an object bound to Python keeps (returned with reference_internal, so
// the array keeps that object alive).
template <class Scalar, std::size_t Columns, class Row>
ArrayOut<Scalar, Columns> view_of(std::vector<Row>& rows) {
  static_assert(sizeof(Row) == Columns * sizeof(Scalar), "a row must be Columns packed scalars");
  return ArrayOut<Scalar, Columns>(reinterpret_cast<Scalar*>(rows.data()), {rows.size(), Columns});
}

inline std::vector<Vec2> to_points(const PointsIn& a) {
  std::vector<Vec2> points(a.shape(0));
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {a(i, 0), a(i, 1)};
  return points;
}

}  // namespace smoothsketch::python
