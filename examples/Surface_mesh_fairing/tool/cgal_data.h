// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The default input of fair-mesh: CGAL's bunny00.

#ifndef SMF_CLI_CGAL_DATA_H
#define SMF_CLI_CGAL_DATA_H

#include <CGAL/config.h>

#include <iostream>
#include <sstream>
#include <string>

namespace smf_cli {

/// `meshes/bunny00.off` of CGAL's data set. `CGAL::data_file_path()` warns
/// on stderr when the file is missing; `check_input()` says so in one line
/// instead, so the warning is silenced.
inline std::string default_input()
{
  std::ostringstream silenced;
  std::streambuf* const cerr = std::cerr.rdbuf(silenced.rdbuf());
  const std::string path = CGAL::data_file_path("meshes/bunny00.off");
  std::cerr.rdbuf(cerr);
  return path;
}

} // namespace smf_cli

#endif // SMF_CLI_CGAL_DATA_H
