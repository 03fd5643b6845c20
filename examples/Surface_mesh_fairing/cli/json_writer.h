// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A minimal JSON writer: objects, arrays, strings (escaped), numbers (a
// non-finite one, which JSON cannot hold, becomes null) and booleans.

#ifndef SMF_CLI_JSON_WRITER_H
#define SMF_CLI_JSON_WRITER_H

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace smf_cli {

class Json_writer
{
public:
  explicit Json_writer(std::ostream& os) : os_(os) {}

  /// Inside an object, call `key()` before each value, object or array.
  Json_writer& key(const std::string& k)
  {
    separate();
    string(k);
    os_ << ": ";
    after_key_ = true;
    return *this;
  }

  Json_writer& begin_object() { return open('{'); }
  Json_writer& end_object() { return close('}'); }
  Json_writer& begin_array() { return open('['); }
  Json_writer& end_array() { return close(']'); }

  Json_writer& value(const std::string& s)
  {
    separate();
    string(s);
    return *this;
  }
  Json_writer& value(const char* s) { return value(std::string(s)); }
  Json_writer& value(bool b)
  {
    separate();
    os_ << (b ? "true" : "false");
    return *this;
  }
  Json_writer& value(double x)
  {
    separate();
    if(!std::isfinite(x))
    {
      os_ << "null";
      return *this;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", x);  // round-trips every double
    os_ << buffer;
    return *this;
  }
  template <typename Integer, typename = std::enable_if_t<std::is_integral<Integer>::value>>
  Json_writer& value(Integer n)
  {
    separate();
    os_ << n;
    return *this;
  }

  /// `key(k).value(v)`.
  template <typename T>
  Json_writer& member(const std::string& k, const T& v)
  {
    return key(k).value(v);
  }

private:
  Json_writer& open(char bracket)
  {
    separate();
    os_ << bracket;
    first_.push_back(true);
    return *this;
  }

  Json_writer& close(char bracket)
  {
    const bool empty = first_.back();
    first_.pop_back();
    if(!empty)
      newline();
    os_ << bracket;
    if(first_.empty())
      os_ << "\n";
    return *this;
  }

  /// The comma and line break before an element (none after a key).
  void separate()
  {
    if(after_key_)
    {
      after_key_ = false;
      return;
    }
    if(first_.empty())
      return;
    if(!first_.back())
      os_ << ",";
    first_.back() = false;
    newline();
  }

  void newline() { os_ << "\n" << std::string(2 * first_.size(), ' '); }

  void string(const std::string& s)
  {
    os_ << '"';
    for(const char c : s)
    {
      if(c == '"' || c == '\\')
        os_ << '\\' << c;
      else if(static_cast<unsigned char>(c) < 0x20)
      {
        char buffer[8];
        std::snprintf(buffer, sizeof(buffer), "\\u%04x", unsigned(static_cast<unsigned char>(c)));
        os_ << buffer;
      }
      else
        os_ << c;
    }
    os_ << '"';
  }

  std::ostream& os_;
  std::vector<bool> first_;  // per open container: no element yet
  bool after_key_ = false;
};

} // namespace smf_cli

#endif // SMF_CLI_JSON_WRITER_H
