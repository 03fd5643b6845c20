// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat arrays fair_mesh() extracts from a mesh, in the mesh's units, for
// the tests that call traits on the rings directly.
#ifndef SMF_TEST_RINGS_H
#define SMF_TEST_RINGS_H

#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>

namespace smf_test {

inline CGAL::Surface_mesh_fairing::internal::Ring_complex rings_of(const Mesh& m)
{
  namespace SMF = CGAL::Surface_mesh_fairing;
  const auto input = SMF::internal::read_face_graph_input(m, SMF::parameters::default_values());
  SMF::internal::Ring_complex rc = SMF::internal::read_face_graph(faces(m), m, input).rc;
  for(SMF::Vector_3d& p : rc.x)
    p = rc.units.position_to_mesh(p);  // back from engine units to the mesh's
  return rc;
}

} // namespace smf_test

#endif // SMF_TEST_RINGS_H
