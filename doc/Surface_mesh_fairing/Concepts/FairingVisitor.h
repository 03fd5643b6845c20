// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
/*!
\ingroup PkgSurfaceMeshFairingConcepts
\cgalConcept

The concept `FairingVisitor` describes the visitor that
`CGAL::Surface_mesh_fairing::fair_mesh()` calls after each iteration, for
example to log or plot \f$ H_{avg} \f$ and \f$ U_{avg} \f$ as the paper's
Fig. 5 does. It is passed with the named parameter `visitor`.

Passed by value, the visitor is copied into the parameter pack and
`fair_mesh()` calls the copy: the caller's object does not see the calls.
Pass `std::ref(visitor)` to have `fair_mesh()` call the caller's object
itself (this is also the way to pass a visitor that is not copy
constructible).

`after_iteration()` is called on a non-`const` object after every iteration,
including the last one, before the stopping test of step 10. It may return
`bool`: `false` asks `fair_mesh()` to stop; the mesh then holds the iteration
just completed, and `Fairing_statistics::stop_reason` is
`Stop_reason::VISITOR_REQUEST`. A visitor whose `after_iteration()` returns
`void` (as `Fairing_visitor_base`'s) never stops the run. This is how a long
run is cancelled, for instance when the user asks to. The mesh itself is
written only when `fair_mesh()` returns; the visitor reads the current
positions from its second argument, valid during the call. An exception
thrown by the visitor leaves `fair_mesh()` with the mesh unchanged.

What the report holds does not depend on the visitor: the named parameter
`report_both_criteria` (`true` by default when a visitor is given) decides
whether each report has both \f$ H_{avg} \f$ and \f$ U_{avg} \f$, or only the
criterion the iteration diffuses (the other is 0, and the work of measuring
it is saved).

\cgalHasModel `CGAL::Surface_mesh_fairing::Fairing_visitor_base`
*/
class FairingVisitor
{
public:
  /// \name Operations
  /// @{

  /*!
  Called after each iteration with what it did and the positions of the
  vertices after it. Returns `true` to go on, `false` to stop after this
  iteration; the return type may also be `void` (never stops).
  */
  bool after_iteration(const CGAL::Surface_mesh_fairing::Iteration_report& report,
                       const CGAL::Surface_mesh_fairing::Vertex_positions& positions);

  /// @}
};
