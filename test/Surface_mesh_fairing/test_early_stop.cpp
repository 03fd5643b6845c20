// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stopping early: a visitor whose after_iteration() returns false, and
// maximum_running_time. The mesh then holds the last completed iteration.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_polyline.h>

#include <sstream>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

// Asks to stop after iteration `last`.
struct Stop_after
{
  std::size_t last;
  std::size_t calls = 0;
  bool after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&)
  {
    ++calls;
    return r.iteration < last;
  }
};

// Returns void: never stops the run.
struct Counter
{
  std::size_t calls = 0;
  void after_iteration(const SMF::Iteration_report&, const SMF::Vertex_positions&) { ++calls; }
};

void visitor_stops_the_run()
{
  Mesh a = noisy_patch(12, 9), b = a;
  Stop_after stop{3};
  const SMF::Fairing_statistics s = SMF::fair_mesh(a, P::visitor(std::ref(stop)).number_of_iterations(20));
  SMF_CHECK(s.number_of_iterations == 3 && stop.calls == 3);
  SMF_CHECK(s.stop_reason == SMF::Stop_reason::VISITOR_REQUEST);
  SMF::fair_mesh(b, P::number_of_iterations(3));
  SMF_CHECK(positions(a) == positions(b));
  std::ostringstream os;
  os << s;
  SMF_CHECK(os.str().find("stopped because: the visitor asked to stop") != std::string::npos);

  Mesh c = noisy_patch(12, 9);
  Counter counter;
  const SMF::Fairing_statistics t = SMF::fair_mesh(c, P::visitor(std::ref(counter)).number_of_iterations(7)
                                                          .minimal_move_decrease(0.));
  SMF_CHECK(t.number_of_iterations == 7 && counter.calls == 7);
  SMF_CHECK(t.stop_reason == SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS);
}

void visitor_stops_a_polyline()
{
  std::vector<Point> line;
  for(int i = 0; i <= 30; ++i)
    line.push_back(Point(i, 0.3 * (i % 2), 0.));
  Stop_after stop{2};
  const SMF::Fairing_statistics s = SMF::fair_polyline(line, P::visitor(std::ref(stop)));
  SMF_CHECK(s.number_of_iterations == 2 && s.stop_reason == SMF::Stop_reason::VISITOR_REQUEST);
}

void running_time_stops_the_run()
{
  Mesh a = noisy_patch(12, 9), b = a;
  const SMF::Fairing_statistics s = SMF::fair_mesh(a, P::maximum_running_time(0.).number_of_iterations(20));
  SMF_CHECK(s.number_of_iterations == 1 && s.stop_reason == SMF::Stop_reason::MAXIMUM_RUNNING_TIME);
  SMF::fair_mesh(b, P::number_of_iterations(1));
  SMF_CHECK(positions(a) == positions(b));
  std::ostringstream os;
  os << s;
  SMF_CHECK(os.str().find("stopped because: the maximum running time was reached") != std::string::npos);

  // The last iteration ends the run by the iteration limit, whatever the time.
  const SMF::Fairing_statistics t = SMF::fair_mesh(b, P::maximum_running_time(0.).number_of_iterations(1));
  SMF_CHECK(t.stop_reason == SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS);

  bool thrown = false;
  try
  {
    SMF::fair_mesh(b, P::maximum_running_time(-1.));
  }
  catch(const CGAL::Precondition_exception&)
  {
    thrown = true;
  }
  SMF_CHECK(thrown);
}

int main()
{
  return run_tests({{"a visitor returning false stops the run", visitor_stops_the_run},
                    {"a visitor returning false stops a polyline", visitor_stops_a_polyline},
                    {"maximum_running_time stops the run", running_time_stops_the_run}});
}
