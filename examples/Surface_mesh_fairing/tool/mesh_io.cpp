// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair-mesh's reading and writing, in a translation unit of its own.
#include "mesh_io.h"

#include "file_checks.h"
#include "obj_file.h"
#include "off_file.h"
#include "ply_file.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <optional>

namespace {

/// The attribute-keeping reader of the format of `path`, or null to read with CGAL.
std::shared_ptr<const smf_cli::Attribute_file> read_records(const std::string& path,
                                                            std::vector<smf_cli::File_point>& points,
                                                            smf_cli::Polygon_list& polygons)
{
  const std::string ext = smf_cli::extension_of(path);
  if(ext == "ply")
    return std::make_shared<smf_cli::Ply_file>(path, points, polygons);
  if(ext == "obj")
    return std::make_shared<smf_cli::Obj_file>(path, points, polygons);
  if(ext == "off")
    return smf_cli::Off_file::read(path, points, polygons);
  return nullptr;
}

smf_cli::Output_mesh output_of(Mesh& mesh, const Tool_input& input)
{
  smf_cli::Output_mesh m;
  m.same_elements = !input.repairs.any();
  m.points.assign(mesh.points().begin(), mesh.points().end());
  if(input.file->has_normals())
  {
    auto normals = mesh.add_property_map<Mesh::Vertex_index, K::Vector_3>("v:fair_mesh_normal").first;
    CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, normals);
    m.normals.assign(normals.begin(), normals.end());
    mesh.remove_property_map(normals);
  }
  if(m.same_elements)
    return m;
  const auto vertex_input = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:input").first;
  const auto face_input = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:input").first;
  for(Mesh::Vertex_index v : vertices(mesh))
    m.vertex_source.push_back(vertex_input[v]);
  for(Mesh::Face_index f : faces(mesh))
  {
    m.face_source.push_back(face_input[f]);
    m.faces.emplace_back();
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, mesh), mesh))
      m.faces.back().push_back(std::size_t(v));
  }
  return m;
}

} // namespace

Tool_input read_tool_mesh(const std::string& path, bool no_repair, Mesh& mesh)
{
  Tool_input input;
  input.path = path;
  std::vector<smf_cli::File_point> points;
  smf_cli::Polygon_list polygons;
  input.file = read_records(path, points, polygons);
  if(input.file == nullptr)
  {
    smf_cli::File_polygons soup;
    if(!CGAL::IO::read_polygon_soup(path, points, soup, CGAL::parameters::verbose(false)))
      throw smf_cli::File_error("cannot read " + path + ": it is not a valid ." + smf_cli::extension_of(path) +
                                " file");
    polygons = smf_cli::Polygon_list::of(soup);
  }
  input.repairs = smf_cli::build_mesh(path, points, polygons, !no_repair, mesh);
  return input;
}

Mesh::Property_map<Mesh::Vertex_index, double> read_rigidity(const Tool_input& input, Mesh& mesh,
                                                             smf_cli::Rigidity_source& s)
{
  CGAL_assertion(input.file != nullptr);  // the options ask for a .ply input
  const std::vector<double> r = smf_cli::rigidities(*input.file, input.path, s);
  auto rigidity = mesh.add_property_map<Mesh::Vertex_index, double>("v:fair_mesh_rigidity", 0.).first;
  std::optional<Mesh::Property_map<Mesh::Vertex_index, std::size_t> > vertex_input;
  if(input.repairs.any())
    vertex_input = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:input").first;
  for(Mesh::Vertex_index v : vertices(mesh))
  {
    rigidity[v] = r[vertex_input ? (*vertex_input)[v] : std::size_t(v)];
    s.rigid_vertices += rigidity[v] == 1.;
  }
  return rigidity;
}

std::vector<K::Point_3> input_positions(const Tool_input& input, Mesh& mesh)
{
  CGAL_assertion(input.file != nullptr);
  std::vector<K::Point_3> points = input.file->input_points();
  if(!input.repairs.any())
    return points;
  const auto vertex_input = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:input").first;
  std::vector<K::Point_3> moved;
  moved.reserve(num_vertices(mesh));
  for(Mesh::Vertex_index v : vertices(mesh))
    moved.push_back(points[vertex_input[v]]);
  return moved;
}

smf_cli::Attribute_notes write_tool_mesh(const smf_cli::Pending_file& file, Mesh& mesh, const Tool_input& input)
{
  if(input.file != nullptr && smf_cli::extension_of(file.path()) == smf_cli::extension_of(input.path))
  {
    input.file->write(file.temporary(), output_of(mesh, input));
    return input.file->notes();
  }
  if(!CGAL::IO::write_polygon_mesh(file.temporary(), mesh, CGAL::parameters::stream_precision(17)))
    throw smf_cli::File_error("cannot write the output " + file.path());
  smf_cli::Attribute_notes notes;
  if(input.file != nullptr)
    notes.dropped.push_back("every attribute of the input: the output is a ." + smf_cli::extension_of(file.path()) +
                            " file, written by CGAL");
  return notes;
}
