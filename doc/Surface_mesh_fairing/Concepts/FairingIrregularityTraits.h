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
equivariant under uniform scaling), for each
moving inner vertex the engine calls `surface_irregularity()` and passes its
result to `surface_irregularity_move()`; for each moving vertex of a boundary
loop, `curve_irregularity()` and `curve_irregularity_move()`. The norm of
`flow()` is the irregularity \f$ U \f$ averaged into \f$ U_{avg} \f$ of the
`CGAL::Surface_mesh_fairing::Iteration_report`. Vertices that never move
(constrained ones, vertices where boundary loops touch, loops of fewer than 3
vertices) are not evaluated. When the visitor is not
`CGAL::Surface_mesh_fairing::Fairing_visitor_base`, the two estimates are also
computed in curvature iterations, for \f$ U_{avg} \f$ only. The functions are
called in no particular order and should depend on their arguments only.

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
  The irregularity estimate at a vertex, returned by `surface_irregularity()`
  and `curve_irregularity()` and read by the two move functions. The engine
  only uses it through `auto` and calls nothing on it but `flow()`
  (`Kostliva_irregularity_traits::Irregularity` also has an
  `is_degenerate()`, which the engine does not call).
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
  Alg. 1 step 6: the irregularity at the vertex `x` of a boundary loop between
  its loop neighbours `prev` and `next`.
  */
  Irregularity curve_irregularity(const CGAL::Surface_mesh_fairing::Vector_3d& prev,
                                  const CGAL::Surface_mesh_fairing::Vector_3d& x,
                                  const CGAL::Surface_mesh_fairing::Vector_3d& next) const;

  /*!
  Alg. 2 steps 7 and 8: the new position of the inner vertex `x`, whose
  estimate is `u`, for the diffusion rate \f$ \lambda_u \f$ `lambda_u`
  (eq. (13)), or the reason why the vertex stays in place.
  */
  CGAL::Surface_mesh_fairing::Move_result
  surface_irregularity_move(const CGAL::Surface_mesh_fairing::Vector_3d& x,
                            const Irregularity& u, double lambda_u) const;

  /*!
  Alg. 1 steps 7 and 8: the new position of the boundary vertex `x`, whose
  estimate is `u`, for the diffusion rate \f$ \lambda_u \f$ `lambda_u`
  (eq. (7)), or the reason why the vertex stays in place.
  */
  CGAL::Surface_mesh_fairing::Move_result
  curve_irregularity_move(const CGAL::Surface_mesh_fairing::Vector_3d& x,
                          const Irregularity& u, double lambda_u) const;

  /// @}
};
