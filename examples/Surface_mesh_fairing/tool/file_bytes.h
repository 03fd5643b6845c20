// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A whole file in memory: the readers check every count against the bytes
// they have before they take anything from it.

#ifndef SMF_CLI_FILE_BYTES_H
#define SMF_CLI_FILE_BYTES_H

#include "errors.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace smf_cli {

/// The bytes of the file `path`, which `what` names in errors ("the input").
inline std::string read_file_bytes(const std::string& path, const std::string& what)
{
  errno = 0;
  std::ifstream is(path, std::ios::binary | std::ios::ate);
  if(!is)
    throw File_error("cannot open " + what + " " + path + ": " + std::strerror(errno));
  const std::streamoff size = is.tellg();
  std::string bytes(size > 0 ? std::size_t(size) : 0, '\0');
  is.seekg(0);
  if(size < 0 || !is.read(&bytes[0], std::streamsize(bytes.size())))
    throw File_error("cannot read " + what + " " + path + ": " + std::strerror(errno));
  return bytes;
}

} // namespace smf_cli

#endif // SMF_CLI_FILE_BYTES_H
