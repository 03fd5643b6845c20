// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing meshes with CGAL, in every format it knows; a file
// that cannot be read says why.

#ifndef SMF_CLI_MESH_IO_H
#define SMF_CLI_MESH_IO_H

#include "errors.h"
#include "file_checks.h"
#include "pending_file.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace smf_cli {

/// Reads a triangle mesh, or throws a `File_error` that says what is wrong with the file.
template <typename Mesh>
void read_triangle_mesh(const std::string& path, Mesh& mesh)
{
  if(!CGAL::IO::read_polygon_mesh(path, mesh, CGAL::parameters::verbose(false)))
  {
    // Only to tell the two failures apart: a syntax error, or faces that
    // do not form a manifold, consistently oriented surface.
    typedef typename boost::property_traits<
        typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type Point;
    std::vector<Point> points;
    std::vector<std::vector<std::size_t> > polygons;
    if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
      throw File_error("cannot read " + path + ": it is not a valid ." + extension_of(path) + " file");
    throw File_error("cannot read " + path + " as a surface: its " + std::to_string(polygons.size()) +
                     " faces do not form a manifold, consistently oriented mesh");
  }
  if(faces(mesh).empty())
    throw File_error("the input " + path + " has no face");
  if(!CGAL::is_triangle_mesh(mesh))
  {
    std::size_t polygons = 0;
    for(auto f : faces(mesh))
      polygons += CGAL::is_triangle(halfedge(f, mesh), mesh) ? 0 : 1;
    throw File_error("the input " + path + " is not a triangle mesh: " + std::to_string(polygons) + " of its " +
                     std::to_string(faces(mesh).size()) + " faces have more than 3 sides");
  }
}

/// Writes `mesh` to the pending file, all digits of its coordinates.
template <typename Mesh>
void write_mesh(const Pending_file& file, const Mesh& mesh)
{
  if(!CGAL::IO::write_polygon_mesh(file.temporary(), mesh, CGAL::parameters::stream_precision(17)))
    throw File_error("cannot write the output " + file.path());
}

} // namespace smf_cli

#endif // SMF_CLI_MESH_IO_H
