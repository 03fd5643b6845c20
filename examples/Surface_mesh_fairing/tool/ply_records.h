// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the records of a PLY file are: each element's section of the file,
// each record's end and the span of each of its values, checked against the
// bytes the file has before anything is taken from a count.

#ifndef SMF_CLI_PLY_RECORDS_H
#define SMF_CLI_PLY_RECORDS_H

#include "ply_header.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace smf_cli {

/// Where a value is: its token in ASCII, its bytes (with a list's count) in binary.
struct Span
{
  std::size_t begin = 0, end = 0;
};

class Ply_records
{
public:
  static constexpr std::size_t none = std::size_t(-1);

  /// Parses the header of `bytes` and finds every element's records; throws `File_error`.
  Ply_records(const std::string& path, const std::string& bytes)
    : path_(path), bytes_(&bytes), header_(read_ply_header(bytes, path)), binary_(header_.encoding)
  {
    for(const Ply_element& e : header_.elements)
      one_lists_.push_back(one_list_of(e));
    std::size_t at = header_.size, line = header_.lines.size();
    for(std::size_t e = 0; e < header_.elements.size(); ++e)
    {
      sections_.push_back(at);
      first_lines_.push_back(line);
      at = skip_element(e, at);
      line += std::size_t(header_.elements[e].count);
    }
    sections_.push_back(at);
  }

  const std::string& path() const { return path_; }
  const Ply_header& header() const { return header_; }
  const Ply_element& element(std::size_t e) const { return header_.elements[e]; }
  bool ascii() const { return header_.encoding == Ply_encoding::ASCII; }
  const Ply_binary& binary() const { return binary_; }
  /// The file's bytes; the same string as given, which may have been freed and read again since.
  const std::string& bytes() const { return *bytes_; }
  /// Where the records of element `e` start, and for `e` the number of elements, where the last ends.
  std::size_t section(std::size_t e) const { return sections_[e]; }
  /// The bytes after the last element.
  std::size_t trailing_bytes() const { return bytes_->size() - sections_.back(); }

  /// The element named `name`, or `none`.
  std::size_t find(const std::string& name) const
  {
    for(std::size_t e = 0; e < header_.elements.size(); ++e)
      if(header_.elements[e].name == name)
        return e;
    return none;
  }

  /// The end of record `i` of element `e`, which starts at `at` (in ASCII,
  /// after its line end); `spans`, if given, gets where each value is.
  std::size_t skip_record(std::size_t e, std::size_t i, std::size_t at, Span* spans = nullptr) const
  {
    return ascii() ? skip_line(e, i, at, spans) : skip_binary(e, i, at, spans);
  }

  /// The end of the content of the ASCII record that starts at `at` and ends at `next` (its line end excluded).
  std::size_t content_end(std::size_t at, std::size_t next) const
  {
    std::size_t end = next;
    if(end > at && (*bytes_)[end - 1] == '\n')
      --end;
    if(end > at && (*bytes_)[end - 1] == '\r')
      --end;
    return end;
  }

  /// The scalar value of property `p` of record `i` of element `e` at `s`: checked
  /// to be a number of the property's type, finite.
  double value(std::size_t e, std::size_t i, const Ply_property& p, const Span& s) const
  {
    if(!ascii())
    {
      const double x = binary_.get(&(*bytes_)[s.begin], p.type);
      if(!std::isfinite(x))
        throw bad(e, i, s.begin, "its " + p.name + " is not a finite number");
      return x;
    }
    return text_value(e, i, p.name, p.type, Token{&(*bytes_)[s.begin], &(*bytes_)[s.end]});
  }

  /// The items of a list: how many, and where the next one is.
  struct List
  {
    std::size_t n = 0;
    std::size_t at = 0, end = 0;
  };

  /// The list property `p` at `s`.
  List list(std::size_t e, std::size_t i, const Ply_property& p, const Span& s) const
  {
    List l;
    l.end = s.end;
    if(!ascii())
    {
      l.n = std::size_t(binary_.get(&(*bytes_)[s.begin], p.count_type));
      l.at = s.begin + size_of(p.count_type);
      return l;
    }
    Tokens t(&(*bytes_)[s.begin], &(*bytes_)[s.end]);
    const Token count = t.next();
    l.n = list_count(e, i, p, count, t.left());
    l.at = offset(count.end);
    return l;
  }

  /// The next item of the list `l` of property `p`.
  double item(std::size_t e, std::size_t i, const Ply_property& p, List& l) const
  {
    if(!ascii())
    {
      const double x = binary_.get(&(*bytes_)[l.at], p.type);
      l.at += size_of(p.type);
      return x;
    }
    Tokens t(&(*bytes_)[l.at], &(*bytes_)[l.end]);
    const Token token = t.next();
    l.at = offset(token.end);
    return text_value(e, i, p.name, p.type, token);
  }

  /// A binary record whose only list is `list`: the bytes before and after it.
  struct One_list
  {
    std::size_t list = none;
    std::size_t before = 0, after = 0;
  };
  /// The layout of element `e` if its binary records have one list, else `list` is `none`.
  const One_list& one_list(std::size_t e) const { return one_lists_[e]; }

  /// The list of record `i` of element `e` at `at`, which has one list (see `one_list()`), in `l`;
  /// returns the end of the record.
  std::size_t skip_one_list(std::size_t e, std::size_t i, std::size_t at, List& l) const
  {
    const One_list& o = one_lists_[e];
    const Ply_property& q = element(e).properties[o.list];
    room(e, i, at, o.before + size_of(q.count_type));
    const double count = binary_.get(&(*bytes_)[at + o.before], q.count_type);
    if(count < 0.)
      throw bad(e, i, at, "the item count of its list " + q.name + " is negative (" +
                              std::to_string(std::int64_t(count)) + ")");
    l.n = std::size_t(count);
    l.at = at + o.before + size_of(q.count_type);
    room(e, i, l.at, l.n * size_of(q.type) + o.after);
    l.end = l.at + l.n * size_of(q.type);
    return l.end + o.after;
  }

  /// "line N" in ASCII, "NAME K (counted from 0) at byte B" in binary: where record `i` of `e` is.
  File_error bad(std::size_t e, std::size_t i, std::size_t at, const std::string& what) const
  {
    if(ascii())
      return line_error(path_, first_lines_[e] + i, what);
    return File_error("cannot read " + path_ + ": " + element(e).name + " " + std::to_string(i) +
                      " (counted from 0) at byte " + std::to_string(at) + ": " + what);
  }

private:
  /// The end of element `e`, whose records start at `at`.
  std::size_t skip_element(std::size_t e, std::size_t at) const
  {
    const Ply_element& el = element(e);
    const std::size_t left = bytes_->size() - at;
    // A record takes at least a line (ASCII) or its scalars' bytes (binary):
    // a count the file cannot hold is refused before any loop runs.
    const std::size_t least = ascii() ? 1 : el.min_record_size();
    if(least > 0 && el.count > left / least)
      throw File_error("cannot read " + path_ + ": its header declares " + std::to_string(el.count) + " " +
                       el.name + " records, more than the " + std::to_string(left) + " bytes after it can hold");
    if(!ascii() && !el.has_lists())
      return at + std::size_t(el.count) * least;
    if(one_lists_[e].list != none)
      return skip_one_list_element(e, at);
    for(std::size_t i = 0; i < el.count; ++i)
      at = skip_record(e, i, at);
    return at;
  }

  /// `skip_element()` of a binary element with one list, the faces of most files: a loop of its own.
  std::size_t skip_one_list_element(std::size_t e, std::size_t at) const
  {
    const One_list& o = one_lists_[e];
    const Ply_property& q = element(e).properties[o.list];
    const std::size_t count_size = size_of(q.count_type), item_size = size_of(q.type), size = bytes_->size();
    for(std::size_t i = 0; i < element(e).count; ++i)
    {
      if(o.before + count_size > size - at)
        room(e, i, at, o.before + count_size);  // throws
      const double count = binary_.get(&(*bytes_)[at + o.before], q.count_type);
      if(count < 0.)
        throw bad(e, i, at, "the item count of its list " + q.name + " is negative (" +
                                std::to_string(std::int64_t(count)) + ")");
      at += o.before + count_size;
      const std::size_t rest = std::size_t(count) * item_size + o.after;
      if(rest > size - at)
        room(e, i, at, rest);  // throws
      at += rest;
    }
    return at;
  }

  One_list one_list_of(const Ply_element& e) const
  {
    One_list o;
    if(ascii())
      return o;
    for(std::size_t p = 0; p < e.properties.size(); ++p)
    {
      const Ply_property& q = e.properties[p];
      if(q.is_list && o.list != none)
        return One_list();
      if(q.is_list)
        o.list = p;
      else
        (o.list == none ? o.before : o.after) += size_of(q.type);
    }
    return o;
  }

  std::size_t skip_binary(std::size_t e, std::size_t i, std::size_t at, Span* spans) const
  {
    const Ply_element& el = element(e);
    for(std::size_t p = 0; p < el.properties.size(); ++p)
    {
      const Ply_property& q = el.properties[p];
      const std::size_t begin = at;
      std::size_t n = 1;
      if(q.is_list)
      {
        room(e, i, at, size_of(q.count_type));
        const double count = binary_.get(&(*bytes_)[at], q.count_type);
        if(count < 0.)
          throw bad(e, i, at, "the item count of its list " + q.name + " is negative (" +
                                  std::to_string(std::int64_t(count)) + ")");
        n = std::size_t(count);
        at += size_of(q.count_type);
      }
      room(e, i, at, n * size_of(q.type));
      at += n * size_of(q.type);
      if(spans != nullptr)
        spans[p] = Span{begin, at};
    }
    return at;
  }

  void room(std::size_t e, std::size_t i, std::size_t at, std::size_t n) const
  {
    if(n > bytes_->size() - at)
      throw bad(e, i, at, "the file ends inside it");
  }

  /// An ASCII record: one line, a token per scalar, a count and its items per list.
  std::size_t skip_line(std::size_t e, std::size_t i, std::size_t at, Span* spans) const
  {
    const Ply_element& el = element(e);
    if(at >= bytes_->size())
      throw bad(e, i, at, "the file ends before this " + el.name + " record");
    std::size_t next = bytes_->find('\n', at);
    next = next == std::string::npos ? bytes_->size() : next + 1;
    Tokens t(&(*bytes_)[at], bytes_->data() + content_end(at, next));
    for(std::size_t p = 0; p < el.properties.size(); ++p)
    {
      const Ply_property& q = el.properties[p];
      Token first = t.next();
      std::size_t n = 1;
      if(q.is_list)
        n = list_count(e, i, q, first, t.left()) + 1;
      Token last = first;
      for(std::size_t k = 1; k < n; ++k)
        last = t.next();
      if(last.empty())
        throw bad(e, i, at, "the " + el.name + " record has fewer values than its properties");
      if(spans != nullptr)
        spans[p] = Span{offset(first.begin), offset(last.end)};
    }
    if(!t.done())
      throw bad(e, i, at, "the " + el.name + " record has more values than its " +
                              std::to_string(el.properties.size()) + " properties");
    return next;
  }

  /// The `token` that starts the list `p`: a whole number of items that the `left` bytes after it can hold.
  std::size_t list_count(std::size_t e, std::size_t i, const Ply_property& p, const Token& token,
                         std::size_t left) const
  {
    std::uint64_t n = 0;
    if(!parse_count(token, n, std::uint64_t(highest_of(p.count_type))) || n > left)
      throw bad(e, i, offset(token.begin), "the item count '" + token.text() + "' of its list " + p.name +
                                               " is not a whole number of items that the line holds");
    return std::size_t(n);
  }

  double text_value(std::size_t e, std::size_t i, const std::string& name, Ply_type type, const Token& token) const
  {
    double x = 0.;
    std::int64_t n = 0;
    const bool ok = is_float(type) ? parse_real(token, x) : parse_integer(token, n);
    if(!is_float(type))
      x = double(n);
    if(!ok || x < lowest_of(type) || x > highest_of(type))
      throw bad(e, i, offset(token.begin), "its " + name + " '" + token.text() + "' is not " +
                                               (is_float(type) ? "a finite number" : "a whole number") +
                                               " of the type " + name_of(type));
    return x;
  }

  std::size_t offset(const char* p) const { return std::size_t(p - bytes_->data()); }

  std::string path_;
  const std::string* bytes_;
  Ply_header header_;
  Ply_binary binary_;
  std::vector<std::size_t> sections_;
  std::vector<std::size_t> first_lines_;  // the line of each element's first record, for messages
  std::vector<One_list> one_lists_;
};

} // namespace smf_cli

#endif // SMF_CLI_PLY_RECORDS_H
