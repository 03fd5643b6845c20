// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\ingroup PkgSurfaceMeshFairingConcepts
\cgalConcept

The concept `FairingMoveFilter` describes the face test of the safety of
`use_safety_constraints` (the default), passed with the named parameter
`move_filter`, in the manner of the `Bounded_normal_change_filter` of
Surface_mesh_simplification or the `allow_move_functor` of
Polygon_mesh_processing's smoothing.

After the moves of an iteration (and the area correction of the closed
curves) are computed, `fair_mesh()` asks the filter about every face with a
moving corner. When it refuses a face, the moves of the face's moving inner
vertices (of its moving curve vertices if no inner vertex moves) are halved;
a move halved three times is undone. The filter is then asked again about
the faces of the vertices that changed, until it accepts every face. This
ends whatever the filter: a face whose moves are all undone is not asked
about. Shortened and undone moves are counted in the statistics.

`accept()` is called concurrently with `CGAL::Parallel_tag`, and must
depend on its argument only for the result to be the same for any number
of threads.

\cgalHasModel `CGAL::Surface_mesh_fairing::Fold_move_filter`
*/
class FairingMoveFilter
{
public:
  /// \name Operations
  /// @{

  /*!
  Whether the proposed moves of the corners of `f` may be applied together.
  */
  bool accept(const CGAL::Surface_mesh_fairing::Face_move& f) const;

  /// @}
};
