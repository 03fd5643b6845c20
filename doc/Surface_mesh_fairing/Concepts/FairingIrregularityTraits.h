// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\ingroup PkgSurfaceMeshFairingConcepts
\cgalConcept

The concept `FairingIrregularityTraits` describes how
`CGAL::Surface_mesh_fairing::fair_mesh()` measures the irregularity at a
vertex and moves the vertex to reduce it: Alg. 2 steps 6 to 8 at inner
vertices, Alg. 1 steps 6 to 8 at the vertices of boundary loops.

A model is passed with the named parameter `irregularity_traits`; it is
stored by value in the parameter pack and copied once more by `fair_mesh()`,
so it must be copy constructible. All its functions are called on a `const`
object.

<b>How the engine uses a model.</b> In an irregularity iteration, from the
positions \f$ x^k \f$ of the start of the iteration (Jacobi sweep), in the
engine units described in `FairingCurvatureTraits` (a model must be
equivariant under uniform scaling), for each moving inner vertex the engine
calls `surface_irregularity()`, for each moving vertex of a curve
`curve_irregularity()`, and passes the result to `move()` unless it is
degenerate (the vertex then stays in place and counts as
`Move_status::DEGENERATE`). The norm of `flow()` is the irregularity
\f$ U \f$ averaged into \f$ U_{avg} \f$ of the
`CGAL::Surface_mesh_fairing::Iteration_report`. Vertices that never move
(constrained ones, vertices where boundary loops touch, loops of fewer than 3
vertices) are not evaluated. With `report_both_criteria` (the default when a
visitor is given), the estimates are also computed in curvature iterations,
for \f$ U_{avg} \f$ only. The functions are called in no particular order and should depend on
their arguments only.

The position of a `Move_status::MOVED` result becomes \f$ x^{k+1} \f$ unless
it is not finite (it is then counted as `Move_status::DEGENERATE`); any other
status keeps the vertex where it is for this iteration and is counted in
`CGAL::Surface_mesh_fairing::Fairing_statistics`.

\cgalHasModel `CGAL::Surface_mesh_fairing::Kostliva_irregularity_traits`

\sa `FairingCurvatureTraits`
*/
class FairingIrregularityTraits
{
public:
  /// \name Types
  /// @{

  /*!
  The irregularity estimate at a vertex, inner (Alg. 2 step 6) or on a curve
  (Alg. 1 step 6), with whatever the move of step 8 needs. One type for both,
  so that `move()` serves both; a model whose moves differ between the two
  (the default one moves inner vertices by \f$ 2\lambda_u \mathbf{U} \f$ and
  curve vertices by \f$ \lambda_u \mathbf{U} \f$) records it in the estimate.
  */
  class Irregularity
  {
  public:
    /*!
    The irregularity flow \f$ \mathbf{U} \f$ (eq. (6) and (12) for the
    default model); its norm is the irregularity \f$ U \f$. Returning a
    `CGAL::Surface_mesh_fairing::Vector_3d` by value is fine as well.
    */
    const CGAL::Surface_mesh_fairing::Vector_3d& flow() const;

    /*!
    Whether the estimate is not defined: the vertex is then kept.
    */
    bool is_degenerate() const;
  };

  /// @}

  /// \name Operations
  /// @{

  /*!
  Alg. 2 step 6: the irregularity at the inner vertex `x` whose direct
  neighbours, in the cyclic order of the faces around `x`, are `ring`.
  `ring.size()` may be any number.
  */
  Irregularity surface_irregularity(const CGAL::Surface_mesh_fairing::Vector_3d& x,
                                    const CGAL::Surface_mesh_fairing::Ring& ring) const;

  /*!
  Alg. 1 step 6: the irregularity at the vertex `x` of a curve between its
  curve neighbours `prev` and `next`.
  */
  Irregularity curve_irregularity(const CGAL::Surface_mesh_fairing::Vector_3d& prev,
                                  const CGAL::Surface_mesh_fairing::Vector_3d& x,
                                  const CGAL::Surface_mesh_fairing::Vector_3d& next) const;

  /*!
  Steps 7 and 8 of Alg. 2 and Alg. 1: the new position of the vertex `x`,
  whose estimate `u` is not degenerate, for the diffusion rate
  \f$ \lambda_u \f$ `lambda_u` (eq. (13) and (7)), or the reason why the
  vertex stays in place.
  */
  CGAL::Surface_mesh_fairing::Move_result
  move(const CGAL::Surface_mesh_fairing::Vector_3d& x, const Irregularity& u, double lambda_u) const;

  /// @}
};
