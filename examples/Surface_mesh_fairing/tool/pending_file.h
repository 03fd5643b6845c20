// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An output file is either written whole or left as it was.

#ifndef SMF_CLI_PENDING_FILE_H
#define SMF_CLI_PENDING_FILE_H

#include "errors.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace smf_cli {

namespace fs = std::filesystem;

/// A file written under a temporary name beside its final one and renamed
/// to it by `commit()`; without a commit the temporary file is removed, and
/// the final one was never touched.
class Pending_file
{
public:
  /// The temporary name keeps the extension, which CGAL reads the format from.
  explicit Pending_file(const std::string& path)
    : path_(path),
      temporary_((fs::path(path).parent_path() /
                  ("." + fs::path(path).stem().string() + ".partial" + fs::path(path).extension().string()))
                     .string())
  {}
  Pending_file(const Pending_file&) = delete;
  Pending_file& operator=(const Pending_file&) = delete;
  ~Pending_file()
  {
    std::error_code ec;
    if(!committed_)
      fs::remove(temporary_, ec);
  }

  /// The final name.
  const std::string& path() const { return path_; }
  /// Where to write.
  const std::string& temporary() const { return temporary_; }

  /// Gives the file its final name.
  void commit()
  {
    std::error_code ec;
    fs::rename(temporary_, path_, ec);
    if(ec)
      throw File_error("cannot write the output " + path_ + ": " + ec.message());
    committed_ = true;
  }

private:
  std::string path_;
  std::string temporary_;
  bool committed_ = false;
};

/// Writes `text` to the pending file.
inline void write_text(const Pending_file& file, const std::string& text)
{
  std::ofstream os(file.temporary());
  if(!(os << text) || !os.flush())
    throw File_error("cannot write " + file.path());
}

} // namespace smf_cli

#endif // SMF_CLI_PENDING_FILE_H
