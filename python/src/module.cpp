// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module surface_mesh_fairing: numpy in, numpy out. Each call
// reads its arrays into what the C++ entry reads (for fair_mesh() the engine's
// Ring_complex straight from the arrays, as read_face_graph() reads their
// Surface_mesh, or that Surface_mesh where features or a region are found on
// it; points for a soup or a polyline), runs the same engine through the
// internal front end (Engine_settings, fair_ring_complex.h), and returns new
// arrays: the inputs are never written.

#include "arrays.h"
#include "keywords.h"
#include "mesh_input.h"
#include "run_engine.h"

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_polyline.h>
#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_array.h>
#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/extract_from_soup.h>
#include <CGAL/Surface_mesh_fairing/version.h>

#include <CGAL/assertions.h>
#include <CGAL/property_map.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace smf_python {
namespace {

namespace I = SMF::internal;

/// The keywords of one call: the settings, the callback and the threads are read by `Call`; the caller
/// takes its own with take(), and finish() refuses what is left.
class Call
{
public:
  explicit Call(const py::kwargs& kwargs) : kw_(py::dict(kwargs))
  {
    settings = preset_settings(take("preset"));
    const bool report_given = kw_.contains("report_both_criteria");
    read_setting_keywords(kw_, settings);
    py::object callback = take("callback");
    if(!callback.is_none() && !PyCallable_Check(callback.ptr()))
      throw py::type_error("callback must be callable");
    if(!report_given)
      settings.engine.report_both_criteria = !callback.is_none();
    visitor.emplace(callback);
    const py::object t = take("threads");
    threads = t.is_none() ? 0 : to_count("threads", t);
    if(!t.is_none() && (threads < 1 || threads > 1024))
      throw py::value_error("threads must be from 1 to 1024, not " + std::to_string(threads));
    I::check_settings(settings.engine);
  }

  /// The keyword `name`, or None.
  py::object take(const char* name)
  {
    if(!kw_.contains(name))
      return py::none();
    py::object v = kw_[name];
    PyDict_DelItemString(kw_.ptr(), name);
    return v;
  }

  /// \throws TypeError for a keyword no one took
  void finish(const char* function)
  {
    for(auto item : kw_)
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" +
                           std::string(py::str(item.first)) + "'");
  }

  Run_settings settings;
  std::optional<Python_visitor> visitor;
  std::size_t threads = 0;

private:
  py::dict kw_;
};

/// The per-vertex flags of `constrained` (a boolean mask of n), or none.
std::vector<std::uint8_t> constrained_flags(const py::object& constrained, std::size_t n)
{
  std::vector<std::uint8_t> c;
  if(constrained.is_none())
    return c;
  c.resize(n);
  for_each_vertex_value(constrained, "constrained", n, [&](std::size_t i, double x) { c[i] = x != 0.; });
  return c;
}

/// The rigidity of each vertex (n numbers), or none; the engine checks that they lie in [0, 1].
std::vector<double> rigidity_values(const py::object& rigidity, std::size_t n)
{
  std::vector<double> r;
  if(rigidity.is_none())
    return r;
  r.resize(n);
  for_each_vertex_value(rigidity, "rigidity", n, [&](std::size_t i, double x) { r[i] = x; });
  return r;
}

/// The values of `values` as a readable property map, keyed by `Key` (a vertex index or descriptor).
template <typename Key>
struct Vertex_values
{
  typedef Key key_type;
  typedef double value_type;
  typedef double reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<double>* values;
  friend double get(const Vertex_values& m, const Key& k) { return (*m.values)[std::size_t(k)]; }
};

/// Calls `f(map)` with a vertex_rigidity_map of `r`, keyed as `Key`, or with No_rigidity_map if `r` is empty.
template <typename Key, typename F>
auto with_rigidity_map(const std::vector<double>& r, const F& f)
{
  if(r.empty())
    return f(I::No_rigidity_map());
  return f(Vertex_values<Key>{&r});
}

/// The name of a report's criterion, as the tool's report writes it.
std::string criterion_name(SMF::Fairing_criterion c)
{
  switch(c)
  {
    case SMF::Fairing_criterion::CURVATURE: return "curvature";
    case SMF::Fairing_criterion::IRREGULARITY: return "irregularity";
    case SMF::Fairing_criterion::NORMAL_FIELD: return "normal_field";
  }
  return "";
}

/// Whether the keyword `features` asks for any: None and False do not.
bool given(const py::object& features)
{
  return !features.is_none() && !(py::isinstance<py::bool_>(features) && !features.cast<bool>());
}

/// Marks in `sharp` the feature edges `features` asks for: None or False none, "auto" or True those
/// detect_feature_curves() finds at its default angle, a number those at that angle in degrees, a (k, 2)
/// array those edges.
template <typename EdgeMap>
void mark_features(const Mesh& mesh, const py::object& features, EdgeMap sharp)
{
  if(!given(features))
    return;
  double angle = SMF::default_feature_angle;
  if(py::isinstance<py::str>(features))
  {
    if(features.cast<std::string>() != "auto")
      throw py::value_error("features must be 'auto', an angle in degrees or a (k, 2) array of vertex pairs, not '" +
                            features.cast<std::string>() + "'");
  }
  else if(py::isinstance<py::float_>(features) || py::isinstance<py::int_>(features))
  {
    if(!py::isinstance<py::bool_>(features))
      angle = features.cast<double>();
  }
  else
  {
    std::array<std::size_t, 2> e{};
    for_each_index(features, "features", 2, "(k, 2)", num_vertices(mesh),
                   [&](std::size_t row, std::size_t j, std::size_t v) {
                     e[j] = v;
                     if(j == 1)
                       put(sharp, mesh_edge(mesh, e[0], e[1], row), true);
                   });
    return;
  }
  if(!(angle > 0. && angle < 180.))
    throw py::value_error("the feature angle must lie strictly between 0 and 180 degrees, not " + std::to_string(angle));
  SMF::detect_feature_curves(mesh, sharp, SMF::parameters::feature_angle(angle));
}

/// The faces `region` (face indices) of `mesh`, or all of them.
std::vector<Mesh::Face_index> region_faces(const Mesh& mesh, const py::object& region)
{
  if(region.is_none())
    return std::vector<Mesh::Face_index>(faces(mesh).begin(), faces(mesh).end());
  py::array a = as_array(region);
  if(a.ndim() != 1)
    throw py::value_error("region must be a 1D array of face indices, not of shape " + shape_text(a));
  std::vector<Mesh::Face_index> r;
  const py::array column = a.reshape({a.shape(0), py::ssize_t(1)});
  for_each_index(column, "region", 1, "(k,)", num_faces(mesh),
                 [&](std::size_t, std::size_t, std::size_t f) { r.push_back(Mesh::Face_index(Mesh::size_type(f))); });
  return r;
}

/// The keyword `name` of `call` as a bool, `fallback` if not given.
bool take_bool(Call& call, const char* name, bool fallback)
{
  const py::object v = call.take(name);
  return v.is_none() ? fallback : to_bool(name, v);
}

/// Fills `out` (a copy of the input) with the moved positions of `rc`, in `dims` columns.
void write_moved(const I::Ring_complex& rc, Result_coordinates& out, std::size_t dims)
{
  rc.units.for_each_moved(rc.x, [&](std::size_t i, const SMF::Vector_3d& p) {
    for(std::size_t j = 0; j < dims; ++j)
      out.set(i, j, p[j]);
  });
}

/// The Ring_complex of the whole mesh of `x` and `f`, read straight from the arrays as read_face_graph() reads
/// their Surface_mesh, the vertices `fixed` held and, if `constrain_boundary`, those of the boundary; none where
/// the halfedge structure is not unique (then the Surface_mesh says which face is wrong, or reads it).
std::optional<I::Ring_complex> read_arrays(std::vector<SMF::Vector_3d> x, const I::Face_array& f,
                                           std::vector<std::uint8_t> fixed, bool constrain_boundary,
                                           const std::vector<double>& r)
{
  const I::Vertex_incidence at(f, x.size());
  const auto twin = I::corner_twins(f, at);
  if(!twin)
    return std::nullopt;
  if(constrain_boundary)
  {
    fixed.resize(x.size(), 0);
    for(std::size_t c = 0; c < twin->size(); ++c)
      if((*twin)[c] == I::no_twin)
        fixed[I::corner_vertex(f, c)] = fixed[I::corner_vertex(f, I::next_corner(c))] = 1;
  }
  return I::Face_array_reader(std::move(x), f, at, *twin).read(fixed, r);
}

/// The Ring_complex of the faces `region` of the Surface_mesh of `v` and `f`, with the features asked for.
I::Ring_complex read_mesh(const Coordinates& v, const I::Face_array& f, const std::vector<std::uint8_t>& fixed,
                          bool constrain_boundary, const py::object& features,
                          const py::object& region, bool fair_region_border, const std::vector<double>& r)
{
  Mesh mesh = mesh_of_arrays(v, f);
  auto vcm = mesh.add_property_map<Mesh::Vertex_index, bool>("v:smf_constrained", false).first;
  for(Mesh::Vertex_index u : mesh.vertices())
    vcm[u] = (!fixed.empty() && fixed[u]) || (constrain_boundary && mesh.is_border(u));
  auto ecm = mesh.add_property_map<Mesh::Edge_index, bool>("e:smf_feature", false).first;
  mark_features(mesh, features, ecm);
  const std::vector<Mesh::Face_index> faired = region_faces(mesh, region);
  return with_rigidity_map<Mesh::Vertex_index>(r, [&](const auto& rigidity_map) {
    const I::Face_graph_input<decltype(get(CGAL::vertex_point, mesh)), K, decltype(vcm), decltype(ecm),
                              std::decay_t<decltype(rigidity_map)> >
        input{get(CGAL::vertex_point, mesh), K(), vcm, ecm, fair_region_border, rigidity_map};
    py::gil_scoped_release no_gil;  // other Python threads run while the mesh is read
    return I::read_face_graph(faired, mesh, input).rc;
  });
}

py::tuple fair_mesh(const py::handle& vertices, const py::handle& faces, const py::kwargs& kwargs)
{
  const bool guidance_given = kwargs.contains("normal_guidance");  // before Call takes the keywords
  Call call(kwargs);
  const Coordinates v = coordinates(vertices, "vertices", 3, "(n, 3)");
  const bool constrain_boundary = take_bool(call, "constrain_boundary", false);
  const bool fair_region_border = take_bool(call, "fair_region_border", false);
  const py::object constrained = call.take("constrained"), features = call.take("features"),
                   rigidity = call.take("rigidity"), region = call.take("region");
  call.finish("fair_mesh");
  if(given(features) && !guidance_given)
    call.settings.engine.use_normal_guidance = false;  // beside feature curves, as fair-mesh --features

  const std::size_t n = v.size();
  const I::Face_array f = face_array(faces, n);
  const std::vector<std::uint8_t> fixed = constrained_flags(constrained, n);
  const std::vector<double> r = rigidity_values(rigidity, n);
  // The whole mesh without features is read from the arrays; features and regions are found on a Surface_mesh.
  std::optional<I::Ring_complex> rc;
  if(region.is_none() && !given(features))
  {
    std::vector<SMF::Vector_3d> x = positions_of(v);
    py::gil_scoped_release no_gil;  // other Python threads run while the mesh is read
    rc = read_arrays(std::move(x), f, fixed, constrain_boundary, r);
  }
  if(!rc)
    rc = read_mesh(v, f, fixed, constrain_boundary, features, region, fair_region_border, r);
  const SMF::Fairing_statistics stats = run(*rc, call.settings, *call.visitor, call.threads);
  Result_coordinates out(v);
  write_moved(*rc, out, 3);
  return py::make_tuple(out.array(), stats);
}

/// The points of `c` as CGAL points of `Point` (Point_2 or Point_3).
template <typename Point>
std::vector<Point> points_of(const Coordinates& c)
{
  std::vector<Point> points;
  points.reserve(c.size());
  std::array<double, 3> p{};
  const std::size_t dims = std::size_t(c.array.shape(1));
  for_each_coordinate(c, [&](std::size_t, std::size_t j, double x) {
    p[j] = x;
    if(j + 1 < dims)
      return;
    if constexpr(std::is_same<Point, K::Point_2>::value)
      points.emplace_back(p[0], p[1]);
    else
      points.emplace_back(p[0], p[1], p[2]);
  });
  return points;
}

py::tuple fair_triangle_soup(const py::handle& points, const py::handle& triangles, const py::kwargs& kwargs)
{
  Call call(kwargs);
  const Coordinates v = coordinates(points, "points", 3, "(n, 3)");
  const py::object constrained = call.take("constrained"), features = call.take("features"),
                   rigidity = call.take("rigidity");
  call.finish("fair_triangle_soup");

  const std::size_t n = v.size();
  std::vector<std::array<std::size_t, 3> > soup;
  std::array<std::size_t, 3> t{};
  for_each_index(triangles, "triangles", 3, "(m, 3)", n, [&](std::size_t, std::size_t j, std::size_t i) {
    t[j] = i;
    if(j == 2)
      soup.push_back(t);
  });
  std::set<std::pair<std::size_t, std::size_t> > sharp;
  if(!features.is_none())
  {
    std::array<std::size_t, 2> e{};
    for_each_index(features, "features", 2, "(k, 2)", n, [&](std::size_t, std::size_t j, std::size_t i) {
      e[j] = i;
      if(j == 1)
        sharp.insert(std::minmax(e[0], e[1]));
    });
  }
  std::vector<std::uint8_t> fixed = constrained_flags(constrained, n);
  fixed.resize(n, 0);
  const std::vector<double> r = rigidity_values(rigidity, n);
  const std::vector<K::Point_3> x = points_of<K::Point_3>(v);

  Result_coordinates out(v);
  const SMF::Fairing_statistics stats = with_rigidity_map<std::size_t>(r, [&](const auto& rigidity_map) {
    const I::Indexed_input<decltype(CGAL::make_property_map(fixed)), decltype(CGAL::make_boolean_property_map(sharp)),
                           std::decay_t<decltype(rigidity_map)> >
        input{CGAL::make_property_map(fixed), CGAL::make_boolean_property_map(sharp), rigidity_map};
    I::Ring_complex rc = I::read_triangle_soup(x, soup, input);
    const SMF::Fairing_statistics s = run(rc, call.settings, *call.visitor, call.threads);
    write_moved(rc, out, 3);
    return s;
  });
  return py::make_tuple(out.array(), stats);
}

py::tuple fair_polyline(const py::handle& points, const py::kwargs& kwargs)
{
  Call call(kwargs);
  const Coordinates v = coordinates(points, "points", 0, "(n, 2) or (n, 3)");
  const std::size_t dims = std::size_t(v.array.shape(1));
  if(dims != 2 && dims != 3)
    throw py::value_error("points must be an array of shape (n, 2) or (n, 3), not " + shape_text(v.array));
  const bool closed = take_bool(call, "closed", false);
  const py::object constrained = call.take("constrained"), rigidity = call.take("rigidity");
  call.finish("fair_polyline");
  const std::size_t n = v.size();
  if(n < (closed ? 3u : 2u))
    throw py::value_error(std::string("a") + (closed ? " closed" : "n open") + " polyline needs at least " +
                          (closed ? "3" : "2") + " points, not " + std::to_string(n));

  std::vector<std::uint8_t> fixed = constrained_flags(constrained, n);
  fixed.resize(n, 0);
  const std::vector<double> r = rigidity_values(rigidity, n);
  Result_coordinates out(v);
  auto fair = [&](auto x) {
    if(closed)
      x.push_back(x.front());  // CGAL's convention for a closed polyline
    return with_rigidity_map<std::size_t>(r, [&](const auto& rigidity_map) {
      const I::Indexed_input<decltype(CGAL::make_property_map(fixed)),
                             CGAL::Static_boolean_property_map<std::pair<std::size_t, std::size_t>, false>,
                             std::decay_t<decltype(rigidity_map)> >
          input{CGAL::make_property_map(fixed), {}, rigidity_map};
      I::Ring_complex rc = I::read_polyline(x, input);
      const SMF::Fairing_statistics s = run(rc, call.settings, *call.visitor, call.threads);
      write_moved(rc, out, dims);
      return s;
    });
  };
  const SMF::Fairing_statistics stats = dims == 2 ? fair(points_of<K::Point_2>(v)) : fair(points_of<K::Point_3>(v));
  return py::make_tuple(out.array(), stats);
}

py::array detect_feature_curves(const py::handle& vertices, const py::handle& faces, double angle)
{
  const Coordinates v = coordinates(vertices, "vertices", 3, "(n, 3)");
  Mesh mesh = mesh_of_arrays(v, face_array(faces, v.size()));
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:smf_feature", false).first;
  mark_features(mesh, py::float_(angle), sharp);
  std::vector<std::array<std::int64_t, 2> > edges;
  for(Mesh::Edge_index e : mesh.edges())
    if(sharp[e])
    {
      const auto a = std::size_t(mesh.vertex(e, 0)), b = std::size_t(mesh.vertex(e, 1));
      edges.push_back({std::int64_t(std::min(a, b)), std::int64_t(std::max(a, b))});
    }
  py::array_t<std::int64_t> result({py::ssize_t(edges.size()), py::ssize_t(2)});
  std::copy(&edges.data()->front(), &edges.data()->front() + 2 * edges.size(), result.mutable_data());
  return result;
}

const char* stop_reason_name(SMF::Stop_reason r)
{
  switch(r)
  {
    case SMF::Stop_reason::MINIMAL_AVERAGE_MOVE: return "minimal_average_move";
    case SMF::Stop_reason::CONVERGED: return "converged";
    case SMF::Stop_reason::VISITOR_REQUEST: return "visitor_request";
    case SMF::Stop_reason::MAXIMUM_RUNNING_TIME: return "maximum_running_time";
    case SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS: break;
  }
  return "maximum_number_of_iterations";
}

template <typename T>
std::string text_of(const T& x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

const char* fair_mesh_doc = R"(fair_mesh(vertices, faces, **keywords) -> (new_vertices, statistics)

Fairs a triangle mesh (Kostliva, Sara and Matyskova, ISVC 2008) exactly as the
C++ fair_mesh() fairs a Surface_mesh built from the same arrays, bit for bit.

vertices: (n, 3) float64 or float32 array (the result has the same dtype);
faces: (m, 3) array of any integer type, consistently oriented. Neither is
modified; any strides work.

Keywords of the mesh:
    preset: 'paper' (default), 'noise', 'regularity', 'accurate' or 'cad' (see smf.presets);
        the keywords given take precedence; features turn the normal guidance of 'cad' off
    constrain_boundary: keep the boundary vertices in place (C++: vertex_is_constrained_map)
    constrained: boolean mask of n, the vertices that never move (vertex_is_constrained_map)
    features: 'auto' (detect_feature_curves() at 60 degrees), an angle in degrees, or a (k, 2)
        array of vertex pairs: the feature edges, faired as curves (edge_is_constrained_map)
    rigidity: n numbers in [0, 1], each move scaled by 1 - r (vertex_rigidity_map)
    region: face indices, the faces to fair (the FaceRange of fair_mesh())
    fair_region_border: fair the region's border as a curve (fair_region_border)
    callback: callback(report) after each iteration; returning False stops the run (visitor)
    threads: threads of this call, 1 to 1024 (default: all cores)
Keywords of the engine (also taken by fair_triangle_soup() and fair_polyline()):
)";

} // namespace
} // namespace smf_python

PYBIND11_MODULE(surface_mesh_fairing, m)
{
  using namespace smf_python;
  m.doc() = "Mesh fairing of Kostliva, Sara and Matyskova (ISVC 2008), the CGAL package Surface_mesh_fairing:\n"
            "numpy arrays in, numpy arrays out. import surface_mesh_fairing as smf; help(smf.fair_mesh).";
  m.attr("__version__") = CGAL_SURFACE_MESH_FAIRING_VERSION;
  py::options options;
  options.disable_function_signatures();  // each docstring opens with its Python signature

  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const CGAL::Precondition_exception& e)
    {
      PyErr_SetString(PyExc_ValueError, e.message().c_str());
    }
    catch(const std::length_error& e)
    {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<SMF::Fairing_criteria>(m, "Criteria", "The criteria H_avg and U_avg over the moving vertices.")
      .def_readonly("H_avg", &SMF::Fairing_criteria::H_avg)
      .def_readonly("U_avg", &SMF::Fairing_criteria::U_avg)
      .def_readonly("number_of_moving_vertices", &SMF::Fairing_criteria::number_of_moving_vertices)
      .def("__repr__", [](const SMF::Fairing_criteria& c) {
        return "Criteria(H_avg=" + text_of(c.H_avg) + ", U_avg=" + text_of(c.U_avg) +
               ", number_of_moving_vertices=" + std::to_string(c.number_of_moving_vertices) + ")";
      });

  typedef SMF::Fairing_statistics S;
  py::class_<S>(m, "Statistics", "What a call did (C++ Fairing_statistics); repr() reads as fair-mesh's summary.")
      .def_readonly("number_of_iterations", &S::number_of_iterations)
      .def_property_readonly("stop_reason", [](const S& s) { return stop_reason_name(s.stop_reason); },
                             "why the call stopped: 'maximum_number_of_iterations', 'minimal_average_move', "
                             "'converged', 'visitor_request' or 'maximum_running_time'")
      .def_property_readonly("stop_reason_text", [](const S& s) { return SMF::stop_reason_text(s.stop_reason); })
      .def_readonly("last_average_move", &S::last_average_move)
      .def_readonly("last_cycle_average_move", &S::last_cycle_average_move)
      .def_readonly("minimal_average_move", &S::minimal_average_move)
      .def_readonly("mean_edge_length", &S::mean_edge_length)
      .def_readonly("number_of_no_admissible_root_moves", &S::number_of_no_admissible_root_moves)
      .def_readonly("number_of_degenerate_moves", &S::number_of_degenerate_moves)
      .def_readonly("number_of_reverted_moves", &S::number_of_reverted_moves)
      .def_readonly("number_of_shortened_moves", &S::number_of_shortened_moves)
      .def_readonly("number_of_moving_inner_vertices", &S::number_of_moving_inner_vertices)
      .def_readonly("number_of_moving_curve_vertices", &S::number_of_moving_curve_vertices)
      .def_readonly("number_of_boundary_loops", &S::number_of_boundary_loops)
      .def_readonly("number_of_curves", &S::number_of_curves)
      .def_readonly("number_of_corners", &S::number_of_corners)
      .def_readonly("number_of_normal_field_iterations", &S::number_of_normal_field_iterations)
      .def_readonly("criteria_before", &S::criteria_before)
      .def_readonly("criteria_after", &S::criteria_after)
      .def("__repr__", [](const S& s) { return text_of(s); });

  py::class_<Report, std::shared_ptr<Report> >(m, "Report", "What the callback gets after each iteration.")
      .def_property_readonly("iteration", [](const Report& r) { return r.report.iteration; })
      .def_property_readonly("criterion", [](const Report& r) {
        return criterion_name(r.report.criterion);
      })
      .def_property_readonly("H_avg", [](const Report& r) { return r.report.H_avg; })
      .def_property_readonly("U_avg", [](const Report& r) { return r.report.U_avg; })
      .def_property_readonly("average_move", [](const Report& r) { return r.report.average_move; })
      .def("position", &Report::position, py::arg("i"),
           "position(i): the position of vertex i after this iteration, read during the callback only (no copy)")
      .def("__repr__", [](const Report& r) {
        return "Report(iteration=" + std::to_string(r.report.iteration) + ", criterion=" +
               "'" + criterion_name(r.report.criterion) + "'" +
               ", H_avg=" + text_of(r.report.H_avg) + ", U_avg=" + text_of(r.report.U_avg) +
               ", average_move=" + text_of(r.report.average_move) + ")";
      });

  static const std::string mesh_doc = fair_mesh_doc + setting_keywords_doc();
  m.def("fair_mesh", &fair_mesh, py::arg("vertices"), py::arg("faces"), mesh_doc.c_str());
  static const std::string soup_doc =
      "fair_triangle_soup(points, triangles, **keywords) -> (new_points, statistics)\n\n"
      "Fairs a triangle soup as fair_mesh() does, without needing an orientation: the entry for\n"
      "non-orientable surfaces (a Moebius strip). points: (n, 3) float64 or float32; triangles: (m, 3)\n"
      "integers. Keywords: preset, constrained, rigidity, features (a (k, 2) array of vertex pairs),\n"
      "callback, threads, and the engine's:\n" + setting_keywords_doc();
  m.def("fair_triangle_soup", &fair_triangle_soup, py::arg("points"), py::arg("triangles"), soup_doc.c_str());
  static const std::string polyline_doc =
      "fair_polyline(points, *, closed=False, **keywords) -> (new_points, statistics)\n\n"
      "Fairs a polyline by Alg. 1 (2D or 3D): points (n, 2) or (n, 3), not repeated when closed;\n"
      "an open polyline keeps its ends. Keywords: closed, preset, constrained, rigidity, callback,\n"
      "threads, and the engine's:\n" + setting_keywords_doc();
  m.def("fair_polyline", &fair_polyline, py::arg("points"), polyline_doc.c_str());
  m.def("detect_feature_curves", &detect_feature_curves, py::arg("vertices"), py::arg("faces"), py::kw_only(),
        py::arg("angle") = SMF::default_feature_angle,
        "detect_feature_curves(vertices, faces, *, angle=60.0) -> (k, 2) int64 array\n\n"
        "The feature edges detect_feature_curves() finds (normals filtered first, then the curves cleaned\n"
        "up), as pairs of vertex indices, the smaller first: the features keyword of fair_mesh().");
  m.attr("presets") = py::module_::import("types").attr("MappingProxyType")(presets_dict());
}
