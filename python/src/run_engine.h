// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs the engine on a prepared Ring_complex without the GIL: the visitor
// takes it after each iteration only, to call the Python callback and to see
// a Ctrl-C; the thread count is the call's own (a TBB arena), no global state.

#ifndef SMF_PYTHON_RUN_ENGINE_H
#define SMF_PYTHON_RUN_ENGINE_H

#include "keywords.h"

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>
#include <CGAL/Surface_mesh_fairing/Fold_move_filter.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_irregularity_traits.h>
#include <CGAL/Surface_mesh_fairing/internal/fair_ring_complex.h>

#include <pybind11/pybind11.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <variant>

namespace smf_python {

namespace py = pybind11;
namespace SMF = CGAL::Surface_mesh_fairing;

/// What the callback gets after each iteration: the report, and the positions of that moment, which it may
/// read during the call only (they are the engine's, not a copy).
struct Report
{
  SMF::Iteration_report report;
  const SMF::Vertex_positions* positions = nullptr;

  std::array<double, 3> position(std::size_t i) const
  {
    if(positions == nullptr)
      throw py::value_error("the positions of a report can be read during the callback only");
    if(i >= positions->size())
      throw py::index_error("vertex " + std::to_string(i) + " out of range");
    const SMF::Vector_3d p = (*positions)[i];
    return {p[0], p[1], p[2]};
  }
};

/// The visitor: calls `callback(report)` with the GIL, stops if it returns False, raises or Ctrl-C came.
class Python_visitor
{
public:
  explicit Python_visitor(py::object callback) : callback_(std::move(callback)) {}

  bool after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions& positions)
  {
    py::gil_scoped_acquire gil;
    try
    {
      if(PyErr_CheckSignals() != 0)  // a KeyboardInterrupt, or what a signal handler raised
        throw py::error_already_set();
      if(callback_.is_none())
        return true;
      auto report = std::make_shared<Report>(Report{r, &positions});
      const py::object go_on = callback_(report);
      report->positions = nullptr;
      return go_on.is_none() || go_on.cast<bool>();
    }
    catch(py::error_already_set& e)
    {
      error_ = std::move(e);
      return false;
    }
  }

  /// Raises what the callback or a signal raised during the run, if anything.
  void rethrow()
  {
    if(error_)
    {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

private:
  py::object callback_;
  std::optional<py::error_already_set> error_;
};

/// Prepares `rc` and fairs it with `s`, the visitor and `threads` threads (0: TBB's default); the GIL is
/// released meanwhile. Raises what the visitor caught.
inline SMF::Fairing_statistics run(SMF::internal::Ring_complex& rc, const Run_settings& s, Python_visitor& visitor,
                                   std::size_t threads)
{
  namespace I = SMF::internal;
  SMF::Fairing_statistics stats;
  {
    py::gil_scoped_release no_gil;
    I::prepare(rc, s.engine);
    std::visit(
        [&](const auto& curvature) {
          I::Fairing_policies<std::decay_t<decltype(curvature)>, SMF::Kostliva_irregularity_traits,
                              SMF::Fold_move_filter, Python_visitor&>
              policies{curvature, {}, SMF::Fold_move_filter(), visitor};
#ifdef CGAL_LINKED_WITH_TBB
          if(threads != 1)
          {
            tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : int(threads));
            arena.execute([&] { stats = I::run_fairing<CGAL::Parallel_tag>(rc, s.engine, policies); });
            return;
          }
#endif
          stats = I::run_fairing<CGAL::Sequential_tag>(rc, s.engine, policies);
        },
        s.curvature);
  }
  visitor.rethrow();
  return stats;
}

} // namespace smf_python

#endif // SMF_PYTHON_RUN_ENGINE_H
