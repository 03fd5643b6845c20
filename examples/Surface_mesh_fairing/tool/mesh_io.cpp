// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair-mesh's reading and writing, in a translation unit of its own.
#include "mesh_io.h"

#include "file_bytes.h"
#include "file_checks.h"
#include "mesh_repair.h"
#include "obj_file.h"
#include "off_binary_file.h"
#include "off_file.h"
#include "ply_file.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>
#include <optional>

namespace {

/// Reads a format of CGAL's (STL, TS, ...) into `soup`, checked: CGAL's
/// readers check neither the indices nor the coordinates they give.
void read_with_cgal(const std::string& path, smf_cli::Soup& soup)
{
  smf_cli::File_polygons polygons;
  if(!CGAL::IO::read_polygon_soup(path, soup.points, polygons, CGAL::parameters::verbose(false)))
    throw smf_cli::File_error("cannot read " + path + ": it is not a valid ." + smf_cli::extension_of(path) +
                              " file");
  if(soup.points.size() > smf_cli::max_vertices)
    throw smf_cli::File_error("cannot read " + path + ": it has more vertices than a mesh of fair-mesh holds");
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= soup.points.size())
        throw smf_cli::File_error("cannot read " + path + ": face " + std::to_string(f + 1) +
                                  " refers to a vertex that the file does not have");
  soup.polygons = smf_cli::Polygon_list::of(polygons);
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(soup.points[i][c]))
        throw smf_cli::File_error("cannot read " + path + ": vertex " + std::to_string(i + 1) +
                                  " has a coordinate that is not a finite number");
}

} // namespace

smf_cli::Output_mesh output_mesh(Mesh& mesh, const Tool_input& input)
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
  m.merged_into = input.merged_into;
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

std::unique_ptr<const smf_cli::Mesh_file> read_mesh_file(const std::string& path, std::string bytes,
                                                         smf_cli::Soup& soup)
{
  const std::string ext = smf_cli::extension_of(path);
  if(ext == "ply")
    return std::make_unique<smf_cli::Ply_file>(path, std::move(bytes), soup);
  if(ext == "obj")
    return std::make_unique<smf_cli::Obj_file>(path, std::move(bytes), soup);
  if(ext == "off" && smf_cli::is_binary_off(bytes))
    return std::make_unique<smf_cli::Off_binary_file>(path, std::move(bytes), soup);
  if(ext == "off")
    return std::make_unique<smf_cli::Off_file>(path, std::move(bytes), soup);
  return nullptr;
}

Tool_input read_tool_mesh(const std::string& path, bool no_repair, Mesh& mesh)
{
  Tool_input input;
  input.path = path;
  smf_cli::Soup soup;
  const std::string ext = smf_cli::extension_of(path);
  if(ext == "ply" || ext == "obj" || ext == "off")
    input.file = read_mesh_file(path, smf_cli::read_file_bytes(path, "the input"), soup);
  else
    read_with_cgal(path, soup);
  smf_cli::Built_mesh built = smf_cli::build_mesh(path, soup, !no_repair, mesh);
  input.repairs = built.repairs;
  input.merged_into = std::move(built.merged_into);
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
  const std::string ext = smf_cli::extension_of(file.path());
  if(input.file != nullptr && ext == smf_cli::extension_of(input.path))
  {
    std::ofstream os(file.temporary(), std::ios::binary);
    const smf_cli::Attribute_notes notes = input.file->write(os, output_mesh(mesh, input));
    file.check(os);
    return notes;
  }
  bool written = false;
  if(ext == "ts")  // named after the output, not after its temporary file
  {
    std::ofstream os(file.temporary());
    CGAL::IO::set_mode(os, CGAL::IO::ASCII);
    written = CGAL::IO::write_GOCAD(os, file.path().c_str(), mesh, CGAL::parameters::stream_precision(17));
  }
  else
    written = CGAL::IO::write_polygon_mesh(file.temporary(), mesh, CGAL::parameters::stream_precision(17));
  if(!written)
    throw smf_cli::File_error("cannot write the output " + file.path());
  smf_cli::Attribute_notes notes;
  if(input.file != nullptr)
    notes.dropped.push_back("every attribute of the input: the output is a ." + ext + " file, written by CGAL");
  return notes;
}
