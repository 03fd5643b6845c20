// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The drivers' output: JSON objects of numbers, strings, booleans, arrays and
// objects, written in insertion order. Doubles keep 17 significant digits, so
// that the scripts read back the very values the driver computed; non-finite
// values are written as null.
#ifndef SMF_BENCH_JSON_H
#define SMF_BENCH_JSON_H

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace smf_bench {

class Json
{
public:
  Json& set(const std::string& key, const Json& value) { return raw(key, value.str()); }
  Json& set(const std::string& key, const std::string& value) { return raw(key, quoted(value)); }
  Json& set(const std::string& key, const char* value) { return set(key, std::string(value)); }
  Json& set(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  template <typename T, typename = std::enable_if_t<std::is_arithmetic<T>::value>>
  Json& set(const std::string& key, T value)
  {
    return raw(key, number(value));
  }
  template <typename T>
  Json& set(const std::string& key, const std::vector<T>& values)
  {
    std::string s = "[";
    for(std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + element(values[i]);
    return raw(key, s + "]");
  }

  std::string str() const
  {
    std::string s = "{";
    for(std::size_t i = 0; i < members_.size(); ++i)
      s += (i ? ", " : "") + quoted(members_[i].first) + ": " + members_[i].second;
    return s + "}";
  }

  void write(const std::string& file) const
  {
    std::ofstream os(file);
    os << str() << "\n";
    if(!os) throw std::runtime_error("cannot write " + file);
  }

private:
  Json& raw(const std::string& key, const std::string& json)
  {
    members_.emplace_back(key, json);
    return *this;
  }

  template <typename T>
  static std::string number(T v)
  {
    if constexpr(std::is_floating_point<T>::value)
    {
      if(!std::isfinite(v)) return "null";
      char b[32];
      std::snprintf(b, sizeof b, "%.17g", double(v));
      return b;
    }
    else
      return std::to_string(v);
  }

  static std::string element(const Json& j) { return j.str(); }
  static std::string element(const std::string& s) { return quoted(s); }
  template <typename T>
  static std::string element(T v)
  {
    return number(v);
  }

  static std::string quoted(const std::string& s)
  {
    std::string q = "\"";
    for(const char c : s)
    {
      if(c == '"' || c == '\\') q += '\\', q += c;
      else if(c == '\n') q += "\\n";
      else if(c == '\t') q += "\\t";
      else if(static_cast<unsigned char>(c) < 0x20) q += ' ';
      else q += c;
    }
    return q + "\"";
  }

  std::vector<std::pair<std::string, std::string>> members_;
};

} // namespace smf_bench

#endif // SMF_BENCH_JSON_H
