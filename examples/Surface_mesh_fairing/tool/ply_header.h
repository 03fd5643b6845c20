// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The PLY header, its scalar types, and their encoding: ASCII, or binary of
// either byte order.

#ifndef SMF_CLI_PLY_HEADER_H
#define SMF_CLI_PLY_HEADER_H

#include "text_file.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace smf_cli {

enum class Ply_encoding { ASCII, LITTLE_ENDIAN_BINARY, BIG_ENDIAN_BINARY };

enum class Ply_type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };

inline std::size_t size_of(Ply_type t)
{
  static const std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[int(t)];
}

inline bool is_float(Ply_type t) { return t == Ply_type::FLOAT32 || t == Ply_type::FLOAT64; }

/// The name of `t` in a header, as most writers spell it.
inline const char* name_of(Ply_type t)
{
  static const char* names[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double"};
  return names[int(t)];
}

/// The values a `t` holds.
inline double lowest_of(Ply_type t)
{
  static const double lowest[] = {-128., 0., -32768., 0., -2147483648., 0., -double(FLT_MAX), -DBL_MAX};
  return lowest[int(t)];
}
inline double highest_of(Ply_type t)
{
  static const double highest[] = {127., 255., 32767., 65535., 2147483647., 4294967295., double(FLT_MAX), DBL_MAX};
  return highest[int(t)];
}

/// `x` as the nearest value a `t` holds: within the type's range, rounded
/// to an integer or to a float; `clamped` tells whether the range cut it.
inline double to_type(Ply_type t, double x, bool& clamped)
{
  clamped = false;
  if(t == Ply_type::FLOAT64)  // the positions' own type; and float, in range, first: they are most files'
    return x;
  if(t == Ply_type::FLOAT32 && std::abs(x) <= double(FLT_MAX))
    return double(float(x));
  const double y = is_float(t) ? x : std::round(x);
  clamped = y < lowest_of(t) || y > highest_of(t);
  const double in_range = std::clamp(y, lowest_of(t), highest_of(t));
  return t == Ply_type::FLOAT32 ? double(float(in_range)) : in_range;
}

struct Ply_property
{
  std::string name;
  Ply_type type = Ply_type::FLOAT32;  // of the items, for a list
  bool is_list = false;
  Ply_type count_type = Ply_type::UINT8;
  std::size_t header_line = 0;  // its `property` line, among the header's lines
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t header_line = 0;  // its `element` line
  std::vector<Ply_property> properties;

  /// The index of the property `n`, or the number of properties.
  std::size_t find(const std::string& n) const
  {
    return std::size_t(std::find_if(properties.begin(), properties.end(),
                                    [&](const Ply_property& p) { return p.name == n; }) -
                       properties.begin());
  }
  bool has_lists() const
  {
    return std::any_of(properties.begin(), properties.end(), [](const Ply_property& p) { return p.is_list; });
  }
  /// The bytes of a binary record, the lists empty.
  std::size_t min_record_size() const
  {
    std::size_t n = 0;
    for(const Ply_property& p : properties)
      n += size_of(p.is_list ? p.count_type : p.type);
    return n;
  }
};

struct Ply_header
{
  Ply_encoding encoding = Ply_encoding::ASCII;
  std::vector<std::string> lines;  // as they came, `end_header` included, without their line ends
  std::vector<std::string> ends;   // the line end of each, LF or CRLF
  std::string line_end = "\n";    // the first line's, for the records a writer adds
  std::vector<Ply_element> elements;
  std::size_t comments = 0;  // comment and obj_info lines
  std::size_t size = 0;      // of the header in bytes: where the records start
};

/// The type named `word` in a header, by either of its names.
inline bool to_ply_type(const Token& word, Ply_type& t)
{
  static const char* names[][2] = {{"char", "int8"},   {"uchar", "uint8"}, {"short", "int16"},
                                   {"ushort", "uint16"}, {"int", "int32"},  {"uint", "uint32"},
                                   {"float", "float32"}, {"double", "float64"}};
  const std::string w = word.text();
  for(int i = 0; i < 8; ++i)
    if(w == names[i][0] || w == names[i][1])
    {
      t = Ply_type(i);
      return true;
    }
  return false;
}

namespace internal {

/// A `property` line's words after `property`: `TYPE NAME`, `list COUNT ITEM NAME`,
/// or the old `NAME TYPE`; false for anything else.
inline bool parse_ply_property(Tokens words, Ply_property& p)
{
  const Token a = words.next(), b = words.next();
  if(b.empty())
    return false;
  if(a.text() == "list")
  {
    const Token item = words.next(), name = words.next();
    p.is_list = true;
    p.name = name.text();
    return to_ply_type(b, p.count_type) && !is_float(p.count_type) && !name.empty() && to_ply_type(item, p.type);
  }
  if(to_ply_type(a, p.type))
  {
    p.name = b.text();
    return true;
  }
  p.name = a.text();
  return to_ply_type(b, p.type);
}

/// Reads one header line (`l` its number) into `h`; true at `end_header`.
inline bool parse_ply_header_line(const std::string& path, const std::string& line, std::size_t l, Ply_header& h)
{
  const auto bad = [&](const std::string& why) { return line_error(path, l, why); };
  Tokens words(line.data(), line.data() + line.size());
  const std::string keyword = words.next().text();
  if(keyword == "format")
  {
    const std::string f = words.next().text();
    if(f == "ascii")
      h.encoding = Ply_encoding::ASCII;
    else if(f == "binary_little_endian")
      h.encoding = Ply_encoding::LITTLE_ENDIAN_BINARY;
    else if(f == "binary_big_endian")
      h.encoding = Ply_encoding::BIG_ENDIAN_BINARY;
    else
      throw bad("unknown PLY format '" + f + "' (known: ascii, binary_little_endian, binary_big_endian)");
  }
  else if(keyword == "element")
  {
    Ply_element e;
    e.header_line = l;
    e.name = words.next().text();
    const Token count = words.next();
    if(e.name.empty() || !parse_count(count, e.count) || !words.done())
      throw bad("'" + line + "' is not 'element NAME COUNT' with a whole number COUNT");
    h.elements.push_back(e);
  }
  else if(keyword == "property")
  {
    Ply_property p;
    p.header_line = l;
    if(h.elements.empty())
      throw bad("a property comes before any element");
    if(!internal::parse_ply_property(words, p))
      throw bad("'" + line + "' is not 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' with an "
                "integer COUNT_TYPE");
    h.elements.back().properties.push_back(p);
  }
  else if(keyword == "comment" || keyword == "obj_info")
    ++h.comments;
  else if(keyword == "end_header")
    return true;
  else if(!keyword.empty())
    throw bad("unknown PLY header line '" + line + "'");
  return false;
}

} // namespace internal

/// Reads the header at the start of `bytes`; throws on anything but a PLY
/// header (an optional byte order mark, `ply`, lines up to `end_header`).
inline Ply_header read_ply_header(const std::string& bytes, const std::string& path)
{
  Ply_header h;
  const auto not_ply = [&] {
    return File_error("cannot read " + path + ": it is not a PLY file (it does not start with the line 'ply')");
  };
  std::size_t at = 0;
  bool format = false;
  while(at < bytes.size())
  {
    const std::size_t end = bytes.find('\n', at);
    if(end == std::string::npos)
      break;
    std::string line = bytes.substr(at, end - at);
    const bool crlf = !line.empty() && line.back() == '\r';
    if(crlf)
      line.pop_back();
    if(crlf && h.lines.empty())
      h.line_end = "\r\n";
    h.lines.push_back(line);
    h.ends.push_back(crlf ? "\r\n" : "\n");
    at = end + 1;
    if(h.lines.size() == 1)
    {
      if(line != "ply" && line != "\xEF\xBB\xBFply")  // with a byte order mark, written back
        throw not_ply();
      continue;
    }
    format = format || line.compare(0, 7, "format ") == 0;
    if(internal::parse_ply_header_line(path, line, h.lines.size() - 1, h))
    {
      if(!format)
        throw line_error(path, h.lines.size() - 1, "the PLY header has no format line");
      h.size = at;
      return h;
    }
  }
  if(h.lines.empty())
    throw not_ply();
  throw File_error("cannot read " + path + ": its PLY header has no end_header line");
}

/// Scalars of a binary record, swapped from the file's byte order when it is not the machine's.
class Ply_binary
{
public:
  explicit Ply_binary(Ply_encoding e)
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    swap_ = (first == 1) != (e == Ply_encoding::LITTLE_ENDIAN_BINARY);
  }

  double get(const char* p, Ply_type t) const
  {
    char b[8];
    copy(b, p, size_of(t));
    switch(t)
    {
    case Ply_type::INT8: return double(as<std::int8_t>(b));
    case Ply_type::UINT8: return double(as<std::uint8_t>(b));
    case Ply_type::INT16: return double(as<std::int16_t>(b));
    case Ply_type::UINT16: return double(as<std::uint16_t>(b));
    case Ply_type::INT32: return double(as<std::int32_t>(b));
    case Ply_type::UINT32: return double(as<std::uint32_t>(b));
    case Ply_type::FLOAT32: return double(as<float>(b));
    default: return as<double>(b);
    }
  }

  /// Writes `x`, a value that `t` holds (see `to_type()`), as a `t` at `p`.
  void put(char* p, Ply_type t, double x) const
  {
    char b[8];
    switch(t)
    {
    case Ply_type::INT8: from(b, std::int8_t(x)); break;
    case Ply_type::UINT8: from(b, std::uint8_t(x)); break;
    case Ply_type::INT16: from(b, std::int16_t(x)); break;
    case Ply_type::UINT16: from(b, std::uint16_t(x)); break;
    case Ply_type::INT32: from(b, std::int32_t(x)); break;
    case Ply_type::UINT32: from(b, std::uint32_t(x)); break;
    case Ply_type::FLOAT32: from(b, float(x)); break;
    default: from(b, x); break;
    }
    copy(p, b, size_of(t));
  }

private:
  template <typename T>
  static T as(const char* b)
  {
    T x;
    std::memcpy(&x, b, sizeof(T));
    return x;
  }
  template <typename T>
  static void from(char* b, T x)
  {
    std::memcpy(b, &x, sizeof(T));
  }
  void copy(char* to, const char* from, std::size_t n) const
  {
    if(swap_)
      std::reverse_copy(from, from + n, to);
    else
      std::memcpy(to, from, n);
  }
  bool swap_;
};

} // namespace smf_cli

#endif // SMF_CLI_PLY_HEADER_H
