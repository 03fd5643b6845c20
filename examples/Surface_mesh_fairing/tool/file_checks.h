// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The checks of fair-mesh's files, made before any work
// starts: each failure gets a message of its own.

#ifndef SMF_CLI_FILE_CHECKS_H
#define SMF_CLI_FILE_CHECKS_H

#include "errors.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace smf_cli {

namespace fs = std::filesystem;

/// The extensions `CGAL::IO::read_polygon_mesh()` and `write_polygon_mesh()`
/// of CGAL 5.5.1 know (vtp needs VTK).
inline const std::vector<std::string>& mesh_formats()
{
  static const std::vector<std::string> formats = {"off", "obj", "ply", "stl", "ts",
#ifdef CGAL_USE_VTK
                                                   "vtp"
#endif
  };
  return formats;
}

/// The formats as a list for messages: "off, obj, ply, stl, ts".
inline std::string mesh_format_list()
{
  std::string list;
  for(const std::string& f : mesh_formats())
    list += (list.empty() ? "" : ", ") + f;
  return list;
}

/// The extension of the file name, in lower case, without the dot.
inline std::string extension_of(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  if(!ext.empty())
    ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Refuses a mesh file whose extension names no format CGAL reads and writes.
inline void check_mesh_format(const std::string& path)
{
  const std::string ext = extension_of(path);
  if(std::find(mesh_formats().begin(), mesh_formats().end(), ext) == mesh_formats().end())
    throw File_error("unknown mesh format '" + (ext.empty() ? path : "." + ext) + "' of " + path +
                     " (known: " + mesh_format_list() + ")");
}

/// Refuses an input mesh that is missing, not a file, unreadable, or of an unknown format.
inline void check_input(const std::string& path)
{
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if(!fs::exists(st))
    throw File_error("cannot find the input " + path);
  if(!fs::is_regular_file(st))
    throw File_error("the input " + path + " is not a regular file");
  if(!std::ifstream(path))
    throw File_error("cannot open the input " + path + ": " + std::strerror(errno));
  check_mesh_format(path);
}

/// Whether `a` and `b` name the same file: the same file of the file system
/// (through symbolic and hard links), or, for files that do not exist yet, the same path.
inline bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(fs::equivalent(a, b, ec) && !ec)
    return true;
  std::error_code ea, eb;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, ea), ea);
  const fs::path pb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb && pa == pb;
}

/// Refuses an output file that could not be created or replaced: missing
/// directory, a directory in its place, a special file (a FIFO, a device, a
/// socket: the output replaces it by a rename, and opening a FIFO waits for
/// a reader), no permission. Leaves the file system as it was.
inline void check_writable(const std::string& path)
{
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if(!fs::exists(dir, ec))
    throw File_error("the output directory " + dir.string() + " of " + path + " does not exist");
  if(!fs::is_directory(dir, ec))
    throw File_error("the output directory " + dir.string() + " of " + path + " is not a directory");
  const fs::file_status st = fs::status(p, ec);
  if(fs::is_directory(st))
    throw File_error("the output " + path + " is a directory");
  if(!fs::exists(st))
    return;  // Pending_file creates it, or says why it cannot
  if(!fs::is_regular_file(st))
    throw File_error("the output " + path + " is not a regular file (a FIFO, a device or a socket), which " +
                     "fair-mesh would replace: it writes a file whole and then renames it");
  errno = 0;
  const bool opened = bool(std::ofstream(path, std::ios::app));  // app: the content stays
  const int error = errno;
  if(!opened)
    throw File_error("cannot write the output " + path + ": " + std::strerror(error));
}

/// `check_writable()` and `check_mesh_format()`.
inline void check_mesh_output(const std::string& path)
{
  check_mesh_format(path);
  check_writable(path);
}

} // namespace smf_cli

#endif // SMF_CLI_FILE_CHECKS_H
