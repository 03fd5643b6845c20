// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every quality driver does around its experiment: the command line
// `--set NAME --out FILE.json [--data DIR] [--meshes DIR]` plus its own
// options, the set of sets.h, and a JSON file that names the driver and the
// set (and says why when the set's mesh is missing).
#ifndef SMF_BENCH_SET_DRIVER_H
#define SMF_BENCH_SET_DRIVER_H

#include <smf_bench/args.h>
#include <smf_bench/json.h>
#include <smf_bench/sets.h>

#include <iostream>
#include <string>

namespace smf_bench {

struct Set_driver
{
  /// `options`: the driver's own options, for the usage line.
  Set_driver(int argc, char* argv[], const std::string& driver_name, const std::string& options = std::string())
    : args(argc, argv, driver_name + " --set NAME --out FILE.json [--data DIR] [--meshes DIR]" +
                           (options.empty() ? "" : " " + options)),
      driver(driver_name), name(args.get("--set")), out(args.get("--out")),
      data(args.get("--data", SMF_DEFAULT_MESH_DIR)), meshes(args.get("--meshes", ""))
  {}

  /// After reading the driver's own options from `args`: builds the set. If
  /// its mesh is missing, writes the file with the reason and returns false.
  bool start()
  {
    args.done();
    set = make_set(name, data);
    json.set("driver", driver).set("set", set_json(set));
    if(set.missing.empty())
    {
      std::cout << "== " << driver << " " << name << ": " << num_vertices(set.mesh) << " vertices" << std::endl;
      return true;
    }
    std::cout << "== " << driver << " " << name << " skipped: " << set.missing << std::endl;
    write();
    return false;
  }

  void write() const { json.write(out); }

  Args args;
  const std::string driver, name, out, data;
  const std::string meshes;  // where to write the meshes to render ("": nowhere)
  Input_set set;
  Json json;
};

} // namespace smf_bench

#endif // SMF_BENCH_SET_DRIVER_H
