// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An output file is either written whole or left as it was: it is written
// under a temporary name of its own, beside it, and renamed once complete.

#ifndef SMF_CLI_PENDING_FILE_H
#define SMF_CLI_PENDING_FILE_H

#include "errors.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

namespace smf_cli {

namespace fs = std::filesystem;

/// A file written under a temporary name beside its final one and renamed
/// to it by `commit()`; without a commit the temporary file is removed, and
/// the final one was never touched. The temporary file is `NAME.EXT` in a
/// directory of its own, `.NAME.EXT.XXXXXX.partial/` beside the final file,
/// made unique as `mkdtemp()` does: the directory is created only if
/// nothing has that name (std::filesystem::create_directory, on every
/// system), so no other file is ever written, and the file in it is a new
/// one (which ext4, unlike a file truncated before it is written, does not
/// write back at its close). It keeps the extension, from which CGAL takes the format.
class Pending_file
{
public:
  /// Creates the directory; throws `File_error` naming `path` if it cannot.
  explicit Pending_file(const std::string& path) : path_(path)
  {
    const fs::path p(path);
    std::random_device seed;
    std::mt19937 random(seed());
    const char letters[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    std::error_code ec;
    for(int attempt = 0; attempt < 100; ++attempt)
    {
      std::string tag(6, 'x');
      for(char& c : tag)
        c = letters[random() % 36];
      const fs::path dir = p.parent_path() / ("." + p.filename().string() + "." + tag + ".partial");
      if(fs::create_directory(dir, ec))
      {
        directory_ = dir.string();
        temporary_ = (dir / p.filename()).string();
        return;
      }
      if(ec && ec != std::errc::file_exists)
        break;
    }
    throw File_error("cannot write the output " + path + ": " + (ec ? ec.message() : "no free temporary name"));
  }
  Pending_file(const Pending_file&) = delete;
  Pending_file& operator=(const Pending_file&) = delete;
  ~Pending_file()
  {
    std::error_code ec;
    if(!committed_)
      fs::remove(temporary_, ec);
    fs::remove(directory_, ec);
  }

  /// The final name.
  const std::string& path() const { return path_; }
  /// Where to write.
  const std::string& temporary() const { return temporary_; }

  /// Throws, naming the final file, if `os` failed to write it (errno says why).
  void check(std::ostream& os) const
  {
    if(!os.flush())
      throw File_error("cannot write the output " + path_ +
                       (errno != 0 ? ": " + std::string(std::strerror(errno)) : ""));
  }

  /// Gives the file its final name.
  void commit()
  {
    std::error_code ec;
    fs::rename(temporary_, path_, ec);
    if(ec)
      throw File_error("cannot write the output " + path_ + ": " + ec.message());
    committed_ = true;
    fs::remove(directory_, ec);
  }

private:
  std::string path_;
  std::string directory_;
  std::string temporary_;
  bool committed_ = false;
};

/// Writes `text` to the pending file.
inline void write_text(const Pending_file& file, const std::string& text)
{
  std::ofstream os(file.temporary());
  os << text;
  file.check(os);
}

} // namespace smf_cli

#endif // SMF_CLI_PENDING_FILE_H
