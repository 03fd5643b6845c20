// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\ingroup PkgSurfaceMeshFairingConcepts
\cgalConcept

The concept `FairingCurvatureTraits` describes how
`CGAL::Surface_mesh_fairing::fair_mesh()` measures the curvature at a vertex
and moves the vertex to a position of a prescribed curvature: Alg. 2 steps 2
and 4 at inner vertices, Alg. 1 steps 2 and 4 at the vertices of boundary
loops. The diffusion itself (step 3, eq. (1) and (8)), the signs \f$ s_i \f$
and the choice of the vertices are done by `fair_mesh()`; a model only
provides the estimate and the move.

A model is passed with the named parameter `curvature_traits`; it is stored
by value in the parameter pack and copied once more by `fair_mesh()`, so it
must be copy constructible. All its functions are called on a `const` object.

<b>Units.</b> The engine works on the mesh's positions divided by a power of
two, which is exact and keeps every product of lengths away from overflow and
underflow. A model therefore sees positions in
these engine units and must be equivariant under uniform scaling: any length
it uses must be relative to the neighbourhood, not an absolute number.

<b>How the engine uses a model.</b> In a curvature iteration, from the
positions \f$ x^k \f$ of the start of the iteration (Jacobi sweep):
- `surface_curvature()` is called at every inner surface vertex that moves
  and at every surface neighbour of one (constrained or not);
  `curve_curvature()` at every vertex of a curve (boundary loop, feature
  curve, faired region border) but the two ends of an open curve, including
  the vertices that never move (constrained ones); the two neighbours may
  coincide;
- the curvature of a vertex is \f$ H = \| \f$`flow()`\f$ \| \f$; results with
  `is_degenerate()` are left out of the neighbours' mean \f$ \bar{H} \f$, and
  the sign \f$ s_i \f$ of a neighbour compares its `flow()` with the normal of
  the ring of the vertex (surface) or with the vertex's own `flow()` (curve);
- `move()` is called once for each moving vertex, inner or on a curve, whose
  estimate is not degenerate, with that estimate and the signed target
  \f$ H^{k+1} = (1 - \lambda) H^k + \lambda \bar{H}^k \f$; a positive target
  keeps the vertex on the side of its current flow, a negative one asks it to
  cross its neighbours. A moving vertex whose estimate is degenerate stays in
  place and counts as `Move_status::DEGENERATE`.

The position of a `Move_status::MOVED` result becomes \f$ x^{k+1} \f$ unless
it is not finite (it is then counted as `Move_status::DEGENERATE`); any other
status keeps the vertex where it is for this iteration and is counted in
`CGAL::Surface_mesh_fairing::Fairing_statistics`. With `report_both_criteria`
(the default when a visitor is given), the estimates are also computed in
irregularity iterations, for \f$ H_{avg} \f$ of the
`CGAL::Surface_mesh_fairing::Iteration_report`. The functions are called in
no particular order and should depend on their arguments only.

A model is called one vertex at a time. The package evaluates its own
`CGAL::Surface_mesh_fairing::Kostliva_curvature_traits` four vertices at a
time, with the same result; a class derived from it is a model of its own.

\cgalHasModel `CGAL::Surface_mesh_fairing::Kostliva_curvature_traits`
\cgalHasModel `CGAL::Surface_mesh_fairing::Laplacian_curvature_traits`

\sa `FairingIrregularityTraits`
*/
class FairingCurvatureTraits
{
public:
  /// \name Types
  /// @{

  /*!
  The curvature estimate at a vertex, inner (Alg. 2 step 2) or on a curve
  (Alg. 1 step 2), with whatever the move of step 4 needs. One type for both,
  so that `move()` serves both; a model whose moves differ between the two
  records which one it is in the estimate. Default constructible and copy
  assignable (the engine keeps one per vertex in a `std::vector`).
  */
  class Curvature
  {
  public:
    /*!
    The curvature flow \f$ \mathbf{H} \f$ (eq. (10) and (4) for the default
    model); its norm is the curvature \f$ H \f$. Returning a
    `CGAL::Surface_mesh_fairing::Vector_3d` by value is fine as well.
    */
    const CGAL::Surface_mesh_fairing::Vector_3d& flow() const;

    /*!
    Whether the neighbourhood is degenerate: the vertex is then kept, and it
    is left out of its neighbours' \f$ \bar{H} \f$.
    */
    bool is_degenerate() const;
  };

  /// @}

  /// \name Operations
  /// @{

  /*!
  Alg. 2 step 2: the curvature at the inner vertex `x` whose direct
  neighbours, in the cyclic order of the faces around `x`, are `ring`.
  `ring.size()` may be any number; the result must be marked degenerate
  when the estimate is not defined.
  */
  Curvature surface_curvature(const CGAL::Surface_mesh_fairing::Vector_3d& x,
                              const CGAL::Surface_mesh_fairing::Ring& ring) const;

  /*!
  Alg. 1 step 2: the curvature at the vertex `x` of a curve between its curve
  neighbours `prev` and `next`. Any two of the three points may coincide.
  */
  Curvature curve_curvature(const CGAL::Surface_mesh_fairing::Vector_3d& prev,
                            const CGAL::Surface_mesh_fairing::Vector_3d& x,
                            const CGAL::Surface_mesh_fairing::Vector_3d& next) const;

  /*!
  Step 4 of Alg. 2 and Alg. 1: the position of the vertex `x`, whose
  estimate `k` is not degenerate, at which its curvature is the signed
  target `H_target`, or the reason why the vertex stays in place.
  */
  CGAL::Surface_mesh_fairing::Move_result
  move(const CGAL::Surface_mesh_fairing::Vector_3d& x, const Curvature& k, double H_target) const;

  /// @}
};
