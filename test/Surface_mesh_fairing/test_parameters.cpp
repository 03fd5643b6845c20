// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's parameter packs on the CGAL they are compiled with: every
// member of CGAL's list, whatever macro declares it, chains and stores what
// CGAL's own member stores; packs chain in any order; CGAL functions take them.
#include <smf_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/version.h>

#include <type_traits>
#include <vector>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace P = SMF::parameters;

template <typename T, typename Tag, typename Base>
T stored_type(const CGAL::Named_function_parameters<T, Tag, Base>&);

// The package's member and free function `name` store what CGAL's store, and
// the member returns a pack of the package, which has the package's members.
#define SMF_CHECK_SAME_PARAMETER(name, argument)                                                              \
  do {                                                                                                         \
    auto smf_argument = argument;                                                                              \
    typedef decltype(stored_type(CGAL::parameters::number_of_iterations(1).name(smf_argument))) Cgal_stored;  \
    static_assert(std::is_same<decltype(stored_type(P::number_of_iterations(1).name(smf_argument))),          \
                               Cgal_stored>::value, "member " #name);                                          \
    static_assert(std::is_same<decltype(stored_type(P::name(smf_argument))), Cgal_stored>::value,             \
                  "free function " #name);                                                                     \
    (void)P::number_of_iterations(1).name(smf_argument).curvature_diffusion_rate(0.2);                         \
    (void)P::name(smf_argument).fairing_schedule(SMF::Fairing_schedule{});                                     \
  } while(false)

// Compile-time checks, one parameter for each macro kind of CGAL's list; the
// kinds that keep a reference exist from CGAL 5.6 on.
void members_store_what_cgal_stores()
{
  Mesh m = make_sphere<Mesh>(1, 1.);
  SMF_CHECK_SAME_PARAMETER(vertex_point_map, get(CGAL::vertex_point, m));
  SMF_CHECK_SAME_PARAMETER(use_safety_constraints, true);
#if CGAL_VERSION_NR >= 1050600000
  SMF_CHECK_SAME_PARAMETER(seeds, std::vector<Point>());                // with_compatibility
  SMF_CHECK_SAME_PARAMETER(mark, true);                                 // extra_..._with_compatibility
  std::vector<double> weights;
  typedef decltype(stored_type(P::weights(weights))) Weights;           // ref_only
  static_assert(std::is_same<Weights, std::reference_wrapper<std::vector<double> > >::value, "weights");
  const auto chained = P::number_of_iterations(1).weights(weights).curvature_diffusion_rate(0.2);
  SMF_CHECK(&CGAL::parameters::get_parameter_reference(chained, CGAL::internal_np::weights_param) == &weights);
  const double distance = 0.5;
  typedef decltype(stored_type(P::edge_distance(distance))) Edge_distance;   // cref_only
  static_assert(std::is_same<Edge_distance, std::reference_wrapper<const double> >::value, "edge_distance");
  std::cout << "  CGAL " << CGAL_VERSION_STR << ": the reference-keeping kinds are expanded" << std::endl;
#else
  std::cout << "  CGAL " << CGAL_VERSION_STR << ": no reference-keeping kinds to check" << std::endl;
#endif
}

// A chain reads the same whatever the order of the package's and CGAL's
// parameters, and combine() joins a CGAL pack in either position.
void chains_read_the_same_in_any_order()
{
  const auto a = P::curvature_diffusion_rate(0.3).number_of_iterations(7).use_safety_constraints(false);
  const auto b = P::use_safety_constraints(false).curvature_diffusion_rate(0.3).number_of_iterations(7);
  const auto c = P::combine(CGAL::parameters::number_of_iterations(7).use_safety_constraints(false),
                            P::curvature_diffusion_rate(0.3));
  const auto d = P::combine(P::curvature_diffusion_rate(0.3),
                            CGAL::parameters::use_safety_constraints(false).number_of_iterations(7));
  std::vector<std::vector<Point> > out;
  for(const auto& run : std::vector<std::function<void(Mesh&)> >{
          [&](Mesh& m) { SMF::fair_mesh(m, a); }, [&](Mesh& m) { SMF::fair_mesh(m, b); },
          [&](Mesh& m) { SMF::fair_mesh(m, c); }, [&](Mesh& m) { SMF::fair_mesh(m, d); }})
  {
    Mesh m = make_sphere<Mesh>(3, 1.);
    add_noise(m, 0.2 * mean_edge_length(m), 3);
    run(m);
    out.push_back(positions(m));
  }
  Mesh other = make_sphere<Mesh>(3, 1.);
  add_noise(other, 0.2 * mean_edge_length(other), 3);
  SMF::fair_mesh(other, P::number_of_iterations(7).use_safety_constraints(false));
  for(const auto& o : out)
    SMF_CHECK(o == out.front());
  SMF_CHECK(positions(other) != out.front());   // the rate was read
}

// PMP reads its own parameters from a pack of the package and ignores the
// package's: the result equals that of CGAL's pack with the same CGAL
// parameters. A named pack goes to the range form (the whole-mesh form picks
// the range overload and does not compile, on CGAL 5.5 as on 6.x); a
// temporary goes to either.
void packs_go_to_pmp_functions()
{
  Mesh reference = make_sphere<Mesh>(3, 1.);
  add_noise(reference, 0.1 * mean_edge_length(reference), 4);
  Mesh named = reference, temporary = reference;
  PMP::tangential_relaxation(reference, CGAL::parameters::number_of_iterations(2));
  const auto np = P::curvature_diffusion_rate(0.2).number_of_iterations(2);
  PMP::tangential_relaxation(vertices(named), named, np);
  PMP::tangential_relaxation(temporary, P::number_of_iterations(2).curvature_diffusion_rate(0.2));
  SMF_CHECK(positions(named) == positions(reference));
  SMF_CHECK(positions(temporary) == positions(reference));
  Mesh once = make_sphere<Mesh>(3, 1.);
  add_noise(once, 0.1 * mean_edge_length(once), 4);
  PMP::tangential_relaxation(once, CGAL::parameters::number_of_iterations(1));
  SMF_CHECK(positions(once) != positions(reference));   // number_of_iterations was read
}

int main()
{
  return run_tests({{"members_store_what_cgal_stores", members_store_what_cgal_stores},
                    {"chains_read_the_same_in_any_order", chains_read_the_same_in_any_order},
                    {"packs_go_to_pmp_functions", packs_go_to_pmp_functions}});
}
