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

#if defined(_WIN32)
#include <fcntl.h>
#include <io.h>
#include <sys/stat.h>
#else
#include <fcntl.h>
#include <unistd.h>
#endif

namespace smf_cli {

namespace fs = std::filesystem;

/// Creates `path` if, and only if, no file has that name; false (and `errno` set) otherwise.
inline bool create_new_file(const std::string& path)
{
#if defined(_WIN32)
  int fd = -1;
  if(_sopen_s(&fd, path.c_str(), _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY, _SH_DENYNO, _S_IREAD | _S_IWRITE) != 0)
    return false;
  _close(fd);
#else
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
  if(fd < 0)
    return false;
  ::close(fd);
#endif
  return true;
}

/// A file written under a temporary name beside its final one and renamed
/// to it by `commit()`; without a commit the temporary file is removed, and
/// the final one was never touched. The temporary name,
/// `.NAME.XXXXXX.partial.EXT`, is made unique as `mkstemp()` does: the file
/// is created only if no file has that name, so no other file is ever
/// written. It keeps the extension, from which CGAL takes the format.
class Pending_file
{
public:
  /// Creates the temporary file; throws `File_error` naming `path` if it cannot.
  explicit Pending_file(const std::string& path) : path_(path)
  {
    const fs::path p(path);
    std::random_device seed;
    std::mt19937 random(seed());
    const char letters[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    for(int attempt = 0; attempt < 100; ++attempt)
    {
      std::string tag(6, 'x');
      for(char& c : tag)
        c = letters[random() % 36];
      temporary_ = (p.parent_path() / ("." + p.stem().string() + "." + tag + ".partial" + p.extension().string()))
                       .string();
      errno = 0;
      if(create_new_file(temporary_))
        return;
      if(errno != EEXIST)
        break;
    }
    const int error = errno;
    throw File_error("cannot write the output " + path + ": " + std::strerror(error));
  }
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

  /// Throws, naming the final file, if `os` failed to write it (errno says why).
  void check(std::ostream& os) const
  {
    if(!os.flush())
      throw File_error("cannot write the output " + path_ + (errno != 0 ? ": " + std::string(std::strerror(errno)) : ""));
  }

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
  os << text;
  file.check(os);
}

} // namespace smf_cli

#endif // SMF_CLI_PENDING_FILE_H
