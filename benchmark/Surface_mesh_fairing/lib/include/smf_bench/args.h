// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The drivers' command lines: `--name value` options and `--flag` switches.
// An unknown option, a missing value or any other argument prints the usage
// and exits with status 2.
#ifndef SMF_BENCH_ARGS_H
#define SMF_BENCH_ARGS_H

#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <string>

namespace smf_bench {

class Args
{
public:
  /// `flags`: the options that take no value.
  Args(int argc, char* argv[], std::string usage, std::set<std::string> flags = {})
    : usage_(std::move(usage)), flags_(std::move(flags))
  {
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if(a == "--help" || a == "-h") fail(0);
      if(a.rfind("--", 0) != 0) fail(2, "unexpected argument " + a);
      else if(flags_.count(a)) values_[a] = "1";
      else if(i + 1 < argc) values_[a] = argv[++i];
      else fail(2, a + " needs a value");
    }
  }

  std::string get(const std::string& name, const std::string& fallback)
  {
    known_.insert(name);
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  /// A required option.
  std::string get(const std::string& name)
  {
    const std::string v = get(name, std::string());
    if(v.empty()) fail(2, name + " is required");
    return v;
  }
  unsigned long get_unsigned(const std::string& name, unsigned long fallback)
  {
    const std::string v = get(name, std::string());
    return v.empty() ? fallback : std::stoul(v);
  }
  bool flag(const std::string& name) { return !get(name, std::string()).empty(); }

  /// Call after reading every option: rejects the ones no one asked for.
  void done()
  {
    for(const auto& v : values_)
      if(!known_.count(v.first)) fail(2, "unknown option " + v.first);
  }

  [[noreturn]] void fail(int status, const std::string& why = std::string()) const
  {
    if(!why.empty()) std::cerr << why << "\n";
    (status == 0 ? std::cout : std::cerr) << "usage: " << usage_ << "\n";
    std::exit(status);
  }

private:
  std::string usage_;
  std::set<std::string> flags_, known_;
  std::map<std::string, std::string> values_;
};

} // namespace smf_bench

#endif // SMF_BENCH_ARGS_H
