// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The PLY header and the encoding of its scalars, ASCII and binary of
// either byte order.

#ifndef SMF_CLI_PLY_FORMAT_H
#define SMF_CLI_PLY_FORMAT_H

#include "errors.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace smf_cli {

enum class Ply_encoding { ASCII, LITTLE_ENDIAN_BINARY, BIG_ENDIAN_BINARY };

enum class Ply_type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };

struct Ply_property
{
  std::string name;
  Ply_type type = Ply_type::FLOAT32;  // of the items, for a list
  bool is_list = false;
  Ply_type count_type = Ply_type::UINT8;
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::size_t header_line = 0;  // its `element` line, among the header's lines
  std::vector<Ply_property> properties;

  /// The index of the property `name`, or the number of properties.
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
};

struct Ply_header
{
  Ply_encoding encoding = Ply_encoding::ASCII;
  std::vector<std::string> lines;  // as they came, `end_header` included, without their line ends
  std::string line_end = "\n";
  std::vector<Ply_element> elements;
  std::size_t comments = 0;  // comment and obj_info lines
};

inline std::size_t size_of(Ply_type t)
{
  static const std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[int(t)];
}

inline bool is_float(Ply_type t) { return t == Ply_type::FLOAT32 || t == Ply_type::FLOAT64; }

/// The type named `word` in a header, by either of its names.
inline bool to_ply_type(const std::string& word, Ply_type& t)
{
  static const char* names[][2] = {{"char", "int8"},   {"uchar", "uint8"}, {"short", "int16"},
                                   {"ushort", "uint16"}, {"int", "int32"},  {"uint", "uint32"},
                                   {"float", "float32"}, {"double", "float64"}};
  for(int i = 0; i < 8; ++i)
    if(word == names[i][0] || word == names[i][1])
    {
      t = Ply_type(i);
      return true;
    }
  return false;
}

/// A `property` line's words after `property`: `TYPE NAME`, `list COUNT ITEM NAME`,
/// or the old `NAME TYPE`; false for anything else.
inline bool parse_ply_property(std::istringstream& words, Ply_property& p)
{
  std::string a, b;
  if(!(words >> a >> b))
    return false;
  if(a == "list")
  {
    std::string item;
    p.is_list = true;
    return to_ply_type(b, p.count_type) && !is_float(p.count_type) && (words >> item >> p.name) &&
           to_ply_type(item, p.type);
  }
  if(to_ply_type(a, p.type))
  {
    p.name = b;
    return true;
  }
  p.name = a;
  return to_ply_type(b, p.type);
}

/// Reads a header line by line up to `end_header`; throws on anything else.
inline Ply_header read_ply_header(std::istream& is, const std::string& path)
{
  Ply_header h;
  const auto bad = [&](const std::string& why) { return File_error("cannot read " + path + ": " + why); };
  std::string line;
  while(std::getline(is, line))
  {
    if(!line.empty() && line.back() == '\r')
    {
      line.pop_back();
      h.line_end = "\r\n";
    }
    h.lines.push_back(line);
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(h.lines.size() == 1)
    {
      if(keyword != "ply")
        throw bad("it is not a valid .ply file");
    }
    else if(keyword == "format")
    {
      std::string f;
      words >> f;
      if(f == "ascii")
        h.encoding = Ply_encoding::ASCII;
      else if(f == "binary_little_endian")
        h.encoding = Ply_encoding::LITTLE_ENDIAN_BINARY;
      else if(f == "binary_big_endian")
        h.encoding = Ply_encoding::BIG_ENDIAN_BINARY;
      else
        throw bad("unknown PLY format '" + f + "'");
    }
    else if(keyword == "element")
    {
      Ply_element e;
      e.header_line = h.lines.size() - 1;
      if(!(words >> e.name >> e.count))
        throw bad("bad PLY element line '" + line + "'");
      h.elements.push_back(e);
    }
    else if(keyword == "property")
    {
      Ply_property p;
      if(h.elements.empty() || !parse_ply_property(words, p))
        throw bad("bad PLY property line '" + line + "'");
      h.elements.back().properties.push_back(p);
    }
    else if(keyword == "comment" || keyword == "obj_info")
      ++h.comments;
    else if(keyword == "end_header")
      return h;
    else if(!keyword.empty())
      throw bad("unknown PLY header line '" + line + "'");
  }
  throw bad("its PLY header has no end_header");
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

  /// Writes `x` as a `t` at `p` (integers are given exactly).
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

#endif // SMF_CLI_PLY_FORMAT_H
