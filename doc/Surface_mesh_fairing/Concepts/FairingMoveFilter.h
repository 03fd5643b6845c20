// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\ingroup PkgSurfaceMeshFairingConcepts
\cgalConcept

The concept `FairingMoveFilter` describes the face test of the safety of
`use_safety_constraints` (the default), passed with the named parameter
`move_filter`: a functor on the points of a face, in the manner of the
`allow_move_functor` of Polygon_mesh_processing's smoothing. A generic lambda
is a model:
\code
auto bounded = [limit](const auto& before, const auto& after, const auto& surface_normal) {
  for(std::size_t i = 0; i < 3; ++i)
    if((after[i] - before[i]).norm() > limit)
      return false;
  return true;
};
fair_mesh(mesh, parameters::move_filter(bounded));
\endcode

After the moves of an iteration (and the area correction of the closed
curves) are computed, `fair_mesh()` calls the filter for every face with a
moving corner. When it refuses a face, the moves of the face's moving inner
vertices (of its moving curve vertices if no inner vertex moves) are halved;
a move halved three times is undone. The filter is then asked again about
the faces of the vertices that changed, until it accepts every face. This
ends whatever the filter: a face whose moves are all undone is not asked
about. Shortened and undone moves are counted in the statistics.

The filter is called concurrently with `CGAL::Parallel_tag`, and must
depend on its arguments only for the result to be the same for any number
of threads.

\cgalHasModel `CGAL::Surface_mesh_fairing::Fold_move_filter`
*/
class FairingMoveFilter
{
public:
  /// \name Operations
  /// @{

  /*!
  Whether the moves of the corners of a face from `before` (their positions
  \f$ x^k \f$ at the start of the iteration) to `after` (the proposed
  \f$ x^{k+1} \f$; a corner that does not move has the same point in both)
  may be applied together. `surface_normal()` returns the orientation of the
  surface around the face at \f$ x^k \f$ as a
  `std::optional<CGAL::Surface_mesh_fairing::Vector_3d>`: the sum, over the
  corners with a closed one-ring, of twice the area vector of that ring, each
  oriented like the face where the ring passes through it (a local
  orientation, valid on non-orientable surfaces), or no value if no corner
  has a closed one-ring. It is computed on each call, so a filter calls it
  only when it needs it.
  */
  template <typename SurfaceNormal>
  bool operator()(const CGAL::Surface_mesh_fairing::Face_points& before,
                  const CGAL::Surface_mesh_fairing::Face_points& after,
                  const SurfaceNormal& surface_normal) const;

  /// @}
};
