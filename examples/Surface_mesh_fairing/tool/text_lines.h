// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A text mesh file (OBJ, OFF) as its lines, each kept byte for byte.

#ifndef SMF_CLI_TEXT_LINES_H
#define SMF_CLI_TEXT_LINES_H

#include "errors.h"

#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace smf_cli {

class Text_lines
{
public:
  struct Line
  {
    std::size_t begin, end;  // without the line end
  };

  explicit Text_lines(const std::string& path)
  {
    std::ifstream is(path, std::ios::binary);
    text_.assign(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
    std::size_t at = 0;
    while(at < text_.size())
    {
      std::size_t end = text_.find('\n', at);
      end = end == std::string::npos ? text_.size() : end;
      std::size_t content = end;
      if(content > at && text_[content - 1] == '\r')
        --content, line_end_ = "\r\n";
      lines_.push_back(Line{at, content});
      at = end + 1;
    }
  }

  const std::vector<Line>& lines() const { return lines_; }
  const std::string& text() const { return text_; }
  const std::string& line_end() const { return line_end_; }
  const char* at(std::size_t i) const { return text_.c_str() + i; }

  /// The first non-blank character at or after `i` in `line`.
  std::size_t skip_blanks(const Line& line, std::size_t i) const
  {
    while(i < line.end && (text_[i] == ' ' || text_[i] == '\t'))
      ++i;
    return i;
  }

  /// The end of the token that starts at `i` in `line`.
  std::size_t token_end(const Line& line, std::size_t i) const
  {
    while(i < line.end && text_[i] != ' ' && text_[i] != '\t')
      ++i;
    return i;
  }

  /// Parses `n` numbers from `i` on, setting `values`; the position after them, or `npos` if they are not there.
  std::size_t numbers(const Line& line, std::size_t i, double* values, std::size_t n) const
  {
    for(std::size_t k = 0; k < n; ++k)
    {
      i = skip_blanks(line, i);
      if(i == line.end)
        return std::string::npos;
      char* next = nullptr;
      values[k] = std::strtod(at(i), &next);
      if(next == at(i) || std::size_t(next - text_.c_str()) > token_end(line, i))
        return std::string::npos;
      i = std::size_t(next - text_.c_str());
    }
    return i;
  }

  void append(std::string& out, std::size_t begin, std::size_t end) const { out.append(text_, begin, end - begin); }

private:
  std::string text_;
  std::vector<Line> lines_;
  std::string line_end_ = "\n";
};

/// Writes `out` to `os` once it is large, and at the end.
inline void write_chunk(std::ofstream& os, std::string& out, bool last = false)
{
  if(last || out.size() > (std::size_t(1) << 22))
  {
    os.write(out.data(), std::streamsize(out.size()));
    out.clear();
  }
}

} // namespace smf_cli

#endif // SMF_CLI_TEXT_LINES_H
