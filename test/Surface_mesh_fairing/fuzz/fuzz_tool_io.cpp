// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target for fair-mesh's reader and writer of one format
// (smf_fuzz_extension: "ply", "obj" or "off", which each target defines).
//
// Input: the bytes of a file. A read may refuse it (smf_cli::File_error);
// where it succeeds, what the tool writes from it must read:
// 1. the same elements with the positions moved (and normals, where the file
//    stores some) are written, read again, and written again from what was
//    read: the second file must be the first byte for byte, and hold the
//    same vertices and polygons;
// 2. on a small soup, the mesh the tool builds, repairing it, is written
//    and read again: the vertices and faces written must be those read;
// 3. every scalar vertex property is read as --rigidity reads it.
// Aborts (so that libFuzzer reports) when a check fails or anything but a
// File_error or a CGAL precondition of the repair leaves a call. Seeds: the
// files of make_scan_files, make_round_trip_files and make_hostile_files
// (.ci/sanitizers.sh). Reproduce a finding: fuzz_tool_EXT FILE.

#include "fuzz_check.h"
#include "mesh_io.h"
#include "mesh_repair.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

extern const char* const smf_fuzz_extension;

namespace {

const std::string path = std::string("fuzz.") + smf_fuzz_extension;
std::string last_written;  // printed with a failure

[[noreturn]] void fail(const std::string& what)
{
  std::fprintf(stderr, "\n==fuzz_tool_%s== CHECK FAILED: ", smf_fuzz_extension);
  std::fwrite(what.data(), 1, what.size(), stderr);  // whole, NUL bytes and all
  std::fputs("\n--- last written:\n", stderr);
  std::fwrite(last_written.data(), 1, last_written.size(), stderr);
  std::fputc('\n', stderr);
  std::fflush(stderr);
  std::abort();
}

/// Reads `bytes`, which must be readable if `must`; null if they are not.
std::unique_ptr<const smf_cli::Mesh_file> read(const std::string& bytes, smf_cli::Soup& soup, bool must)
{
  try
  {
    return read_mesh_file(path, bytes, soup);
  }
  catch(const smf_cli::File_error& e)
  {
    if(must)
      fail(std::string("the tool cannot read what it wrote: ") + e.what() + "\n--- written:\n" + bytes);
    return nullptr;
  }
}

std::string write(const smf_cli::Mesh_file& file, const smf_cli::Output_mesh& m)
{
  std::ostringstream os;
  try
  {
    file.write(os, m);
  }
  catch(const smf_cli::File_error& e)
  {
    fail(std::string("the tool cannot write what it read: ") + e.what());
  }
  FUZZ_CHECK(bool(os));
  last_written = os.str();
  return last_written;
}

std::vector<std::vector<std::uint32_t> > polygons_of(const smf_cli::Polygon_list& p)
{
  std::vector<std::vector<std::uint32_t> > v;
  for(std::size_t f = 0; f < p.size(); ++f)
    v.emplace_back(p.begin(f), p.end(f));
  return v;
}

/// The same elements, moved: written, read, written again.
void check_moved(const smf_cli::Mesh_file& file, const smf_cli::Soup& soup)
{
  smf_cli::Output_mesh m;
  for(const smf_cli::File_point& p : soup.points)
    m.points.emplace_back(1.25 * p.x() + 0.37, 1.25 * p.y() - 0.21, 1.25 * p.z() + 0.13);
  if(file.has_normals())
    m.normals.assign(m.points.size(), smf_cli::File_vector(0.6, 0., 0.8));
  const std::string first = write(file, m);
  smf_cli::Soup again;
  const std::unique_ptr<const smf_cli::Mesh_file> read_again = read(first, again, true);
  FUZZ_CHECK(again.points.size() == soup.points.size());
  FUZZ_CHECK(polygons_of(again.polygons) == polygons_of(soup.polygons));
  smf_cli::Output_mesh same;
  same.points = again.points;
  same.normals = m.normals;
  const std::string second = write(*read_again, same);
  if(second != first)
    fail("writing what was read gives another file\n--- first:\n" + first + "\n--- second:\n" + second);
}

/// The mesh built from a small soup, repaired: written and read again.
void check_repaired(std::unique_ptr<const smf_cli::Mesh_file> file, smf_cli::Soup soup)
{
  if(soup.points.size() > 64 || soup.polygons.size() > 64)
    return;
  Tool_input input;
  input.path = path;
  Mesh mesh;
  try
  {
    smf_cli::Built_mesh built = smf_cli::build_mesh(path, soup, true, mesh);
    input.repairs = built.repairs;
    input.merged_into = std::move(built.merged_into);
  }
  catch(const smf_cli::File_error&)
  {
    return;
  }
  catch(const CGAL::Failure_exception&)  // CGAL's repair refusing a soup it cannot orient
  {
    return;
  }
  input.file = std::move(file);
  const smf_cli::Output_mesh m = output_mesh(mesh, input);
  const std::string written = write(*input.file, m);
  smf_cli::Soup again;
  read(written, again, true);
  FUZZ_CHECK(again.points.size() == m.points.size());
  if(m.same_elements)
    return;
  FUZZ_CHECK(again.polygons.size() == m.faces.size());
  // PLY and OFF write the faces in the mesh's order; OBJ puts each where its
  // input face was, and its vertices where theirs were, with all their digits.
  std::vector<std::vector<std::array<double, 3> > > expected, read_back;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    if(path != "fuzz.obj")
      FUZZ_CHECK(std::vector<std::size_t>(again.polygons.begin(f), again.polygons.end(f)) == m.faces[f]);
    expected.emplace_back();
    read_back.emplace_back();
    for(std::size_t v : m.faces[f])
      expected.back().push_back({m.points[v].x(), m.points[v].y(), m.points[v].z()});
    for(const std::uint32_t* v = again.polygons.begin(f); v != again.polygons.end(f); ++v)
      read_back.back().push_back({again.points[*v].x(), again.points[*v].y(), again.points[*v].z()});
  }
  if(path == "fuzz.obj")
  {
    std::sort(expected.begin(), expected.end());
    std::sort(read_back.begin(), read_back.end());
    FUZZ_CHECK(read_back == expected);
  }
}

/// Every scalar vertex property, as --rigidity reads it.
void check_vertex_values(const smf_cli::Mesh_file& file, std::size_t vertices)
{
  std::istringstream names(file.vertex_property_names());
  for(std::string name; std::getline(names >> std::ws, name, ',');)
  {
    std::vector<double> values;
    try
    {
      if(file.vertex_values(name, values))
        FUZZ_CHECK(values.size() == vertices);
    }
    catch(const smf_cli::File_error&)
    {
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  smf_cli::Soup soup;
  std::unique_ptr<const smf_cli::Mesh_file> file = read(bytes, soup, false);
  if(file == nullptr)
    return 0;
  try
  {
    check_moved(*file, soup);
    check_vertex_values(*file, soup.points.size());
    check_repaired(std::move(file), std::move(soup));
  }
  catch(const std::exception& e)
  {
    fail(std::string("unexpected exception: ") + e.what());
  }
  return 0;
}
