// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rings of a few surface vertices side by side, so that the package's
// own curvature estimate (Kostliva_curvature_traits) and the ring normal run
// over vertices in lanes: the same operations, in the same order, on L
// vertices at once.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_BATCH_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_BATCH_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The one-rings of up to `L` surface vertices: lane `l` holds
/// \f$ y_i = x_i - x \f$, the ring of its vertex \f$ x \f$ relative to it, in a
/// structure-of-arrays layout (`y(i)[a * L + l]` is coordinate `a` of
/// \f$ y_i \f$ in lane `l`), so that a loop over the lanes can vectorise.
///
/// Every ring is padded to the longest, `size()`, with copies of its first
/// point: the padded edges \f$ b_i = x_i - x_{i+1} \f$ are zero, so sums over
/// the cyclic ring, taken from the last point down or from the first point up,
/// are those of the unpadded ring exactly (each padded term adds a signed zero).
/// Lanes beyond `number_of_rings()` repeat lane 0, whose results are to be
/// ignored. Rings of up to 16 points are held in place, longer ones on the heap.
template <std::size_t L>
class Ring_batch
{
  static constexpr std::size_t inline_capacity = 16;

public:
  /// An empty batch.
  Ring_batch() : data_(inline_), capacity_(inline_capacity) {}
  /// The batch of the one ring `ring` around `x`, closed.
  Ring_batch(const Vector_3d& x, const Ring& ring) : Ring_batch()
  {
    add(x, ring);
    close();
  }
  Ring_batch(const Ring_batch&) = delete;
  Ring_batch& operator=(const Ring_batch&) = delete;

  /// Adds `ring`, around `x`, as the next lane.
  /// \pre `number_of_rings() < L` and `close()` was not called.
  void add(const Vector_3d& x, const Ring& ring)
  {
    CGAL_precondition(rings_ < L && size_ == 0);
    const std::size_t n = ring.size();
    reserve(n);
    for(std::size_t i = 0; i < n; ++i)
      set(i, rings_, ring[i] - x);
    ring_size_[rings_++] = n;
  }

  /// Pads the rings to the longest and fills the missing lanes.
  /// \pre `number_of_rings() >= 1`.
  void close()
  {
    CGAL_precondition(rings_ >= 1 && size_ == 0);
    for(std::size_t l = 0; l < L; ++l)
      size_ = std::max(size_, l < rings_ ? ring_size_[l] : 0);
    for(std::size_t l = rings_; l < L; ++l)
    {
      ring_size_[l] = ring_size_[0];
      for(std::size_t i = 0; i < ring_size_[0]; ++i)
        set(i, l, point(i, 0));
    }
    for(std::size_t l = 0; l < L; ++l)
      for(std::size_t i = ring_size_[l]; i < size_; ++i)
        set(i, l, ring_size_[l] == 0 ? Vector_3d(Vector_3d::Zero()) : point(0, l));
  }

  /// The number of rings added.
  std::size_t number_of_rings() const { return rings_; }
  /// The number \f$ n \f$ of points of the ring in lane `l` before padding.
  std::size_t ring_size(std::size_t l) const { return ring_size_[l]; }
  /// The padded length of every lane, after `close()`.
  std::size_t size() const { return size_; }
  /// The `3 L` coordinates of \f$ y_i \f$ in every lane, `i < size()`.
  const double* y(std::size_t i) const { return data_ + 3 * L * i; }

private:
  Vector_3d point(std::size_t i, std::size_t l) const
  {
    const double* p = y(i);
    return Vector_3d(p[l], p[L + l], p[2 * L + l]);
  }

  void set(std::size_t i, std::size_t l, const Vector_3d& p)
  {
    double* q = data_ + 3 * L * i;
    q[l] = p[0];
    q[L + l] = p[1];
    q[2 * L + l] = p[2];
  }

  // Room for n points per lane; what was stored stays, the layout being point-major.
  void reserve(std::size_t n)
  {
    if(n <= capacity_)
      return;
    const bool first_growth = heap_.empty();
    heap_.resize(3 * L * n);
    if(first_growth)  // the points stored, not the lanes yet to fill, which hold no values
      for(std::size_t l = 0; l < rings_; ++l)
        for(std::size_t i = 0; i < ring_size_[l]; ++i)
          for(std::size_t a = 0; a < 3; ++a)
            heap_[3 * L * i + a * L + l] = inline_[3 * L * i + a * L + l];
    data_ = heap_.data();
    capacity_ = n;
  }

  double inline_[3 * L * inline_capacity];
  std::vector<double> heap_;
  double* data_;
  std::size_t capacity_;
  std::size_t ring_size_[L] = {};
  std::size_t rings_ = 0, size_ = 0;
};

/// The ring normal in every lane: twice the area vector of the fan of the
/// lane's vertex x, oriented by its ring, sum_i y_i x y_{i+1} from the first point up.
template <std::size_t L>
void ring_normals(const Ring_batch<L>& batch, Vector_3d* normal)
{
  double n[3][L] = {};
  for(std::size_t i = 0, m = batch.size(); i < m; ++i)
  {
    const double *a = batch.y(i), *b = batch.y(i + 1 == m ? 0 : i + 1);
    for(std::size_t l = 0; l < L; ++l)
    {
      n[0][l] += a[L + l] * b[2 * L + l] - a[2 * L + l] * b[L + l];
      n[1][l] += a[2 * L + l] * b[l] - a[l] * b[2 * L + l];
      n[2][l] += a[l] * b[L + l] - a[L + l] * b[l];
    }
  }
  for(std::size_t l = 0; l < L; ++l)
    normal[l] = Vector_3d(n[0][l], n[1][l], n[2][l]);
}

/// The ring normal of x with the ring `ring`.
inline Vector_3d ring_normal(const Vector_3d& x, const Ring& ring)
{
  Vector_3d normal;
  ring_normals(Ring_batch<1>(x, ring), &normal);
  return normal;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_BATCH_H
