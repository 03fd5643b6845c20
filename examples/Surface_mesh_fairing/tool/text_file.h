// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A text mesh file (OBJ, OFF, the records of an ASCII PLY) as lines kept
// byte for byte, and the output of such lines.

#ifndef SMF_CLI_TEXT_FILE_H
#define SMF_CLI_TEXT_FILE_H

#include "errors.h"
#include "numbers.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace smf_cli {

/// "cannot read PATH: line N: WHAT".
inline File_error line_error(const std::string& path, std::size_t line, const std::string& what)
{
  return File_error("cannot read " + path + ": line " + std::to_string(line + 1) + ": " + what);
}

/// The blanks between the values of a line.
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// The tokens of a range of a line, one after the other.
class Tokens
{
public:
  Tokens(const char* begin, const char* end) : at_(begin), end_(end) {}

  /// The next token; an empty one at the end.
  Token next()
  {
    while(at_ != end_ && is_blank(*at_))
      ++at_;
    Token t{at_, at_};
    while(at_ != end_ && !is_blank(*at_))
      ++at_;
    t.end = at_;
    return t;
  }
  /// Whether only blanks are left.
  bool done()
  {
    while(at_ != end_ && is_blank(*at_))
      ++at_;
    return at_ == end_;
  }
  const char* position() const { return at_; }
  /// The number of bytes left, an upper bound of twice the tokens left.
  std::size_t left() const { return std::size_t(end_ - at_); }

private:
  const char* at_;
  const char* end_;
};

/// A text file as its lines: LF or CRLF ends, an optional UTF-8 byte
/// order mark, which is not part of the first line and is written back.
class Text_file
{
public:
  struct Line
  {
    std::size_t begin, end;  // without the line end
  };

  explicit Text_file(std::string text) : text_(std::move(text))
  {
    std::size_t at = text_.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    while(at < text_.size())
    {
      std::size_t end = text_.find('\n', at);
      end = end == std::string::npos ? text_.size() : end;
      std::size_t content = end;
      if(content > at && text_[content - 1] == '\r')
        --content;
      lines_.push_back(Line{at, content});
      at = end + 1;
    }
    if(!lines_.empty() && lines_.front().end < text_.size() && text_[lines_.front().end] == '\r')
      line_end_ = "\r\n";
  }

  std::size_t size() const { return lines_.size(); }
  /// A line but the first that starts with a byte order mark, or `size()`.
  std::size_t stray_bom() const
  {
    for(std::size_t l = 1; l < lines_.size(); ++l)
      if(text_.compare(lines_[l].begin, 3, "\xEF\xBB\xBF") == 0)
        return l;
    return lines_.size();
  }
  const Line& operator[](std::size_t l) const { return lines_[l]; }
  /// The byte order mark, if any.
  std::string_view bom() const { return std::string_view(text_.data(), lines_.empty() ? 0 : lines_[0].begin); }
  /// The line end of the first line, for the lines a writer adds.
  const std::string& line_end() const { return line_end_; }

  std::string_view content(std::size_t l) const
  {
    return std::string_view(text_.data() + lines_[l].begin, lines_[l].end - lines_[l].begin);
  }
  /// What ends line `l`: LF, CRLF, or nothing for the last line of a file without a final line end.
  std::string_view terminator(std::size_t l) const
  {
    const std::size_t next = l + 1 < lines_.size() ? lines_[l + 1].begin : text_.size();
    return std::string_view(text_.data() + lines_[l].end, next - lines_[l].end);
  }
  Tokens tokens(std::size_t l) const { return tokens(l, lines_[l].begin); }
  /// The tokens of line `l` from byte `from` of the file on.
  Tokens tokens(std::size_t l, std::size_t from) const
  {
    return Tokens(text_.data() + from, text_.data() + lines_[l].end);
  }
  /// The byte of the file at `p`, a position in one of its lines.
  std::size_t offset(const char* p) const { return std::size_t(p - text_.data()); }
  /// The first token of line `l`.
  std::string_view keyword(std::size_t l) const
  {
    const Token t = tokens(l).next();
    return std::string_view(t.begin, std::size_t(t.end - t.begin));
  }
  const std::string& text() const { return text_; }

private:
  std::string text_;
  std::vector<Line> lines_;
  std::string line_end_ = "\n";
};

/// The lines of the file `path`, whose content is `bytes`; refuses a byte
/// order mark at the start of a line but the first, which an output may put first.
inline Text_file read_text_file(const std::string& path, std::string bytes)
{
  Text_file text(std::move(bytes));
  if(text.stray_bom() < text.size())
    throw line_error(path, text.stray_bom(), "a byte order mark starts this line; one may only start the file");
  return text;
}

/// Lines written in chunks of a few MiB. A line copied without its line end
/// (the last line of a file without a final one, which may still end in CRs)
/// gets `line_end` once another line follows it, so that records are never
/// glued together.
class Line_output
{
public:
  Line_output(std::ostream& os, std::string line_end) : os_(os), line_end_(std::move(line_end)) {}
  Line_output(const Line_output&) = delete;
  Line_output& operator=(const Line_output&) = delete;
  ~Line_output() { flush(); }

  /// Starts a line: append its content to the result, then call `end()`.
  std::string& begin()
  {
    if(open_)
      out_ += line_end_;
    open_ = false;
    return out_;
  }
  /// Ends the line with `terminator`, or leaves it open if there is none.
  void end(std::string_view terminator)
  {
    if(!terminator.empty())
      out_.append(terminator.data(), terminator.size());
    // A line is closed by its LF only: a last line may end in a lone CR.
    open_ = (terminator.empty() || terminator.back() != '\n') && !line_end_.empty();  // binary records never are
    if(out_.size() > (std::size_t(1) << 22))
      flush();
  }
  /// A whole line.
  void line(std::string_view content, std::string_view terminator)
  {
    begin().append(content.data(), content.size());
    end(terminator);
  }
  /// Bytes that are not a line (a byte order mark).
  void raw(std::string_view bytes) { out_.append(bytes.data(), bytes.size()); }
  const std::string& line_end() const { return line_end_; }

  void flush()
  {
    os_.write(out_.data(), std::streamsize(out_.size()));
    out_.clear();
  }

private:
  std::ostream& os_;
  std::string line_end_;
  std::string out_;
  bool open_ = false;
};

} // namespace smf_cli

#endif // SMF_CLI_TEXT_FILE_H
