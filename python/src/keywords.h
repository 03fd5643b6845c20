// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The keyword arguments of the engine's settings, named as fair-mesh's
// options, and the presets by name. The table `setting_keywords()` is the one
// place where a keyword maps to a setting: a new one is one line there, and
// the docstrings list it from the same line.

#ifndef SMF_PYTHON_KEYWORDS_H
#define SMF_PYTHON_KEYWORDS_H

#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/Laplacian_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace smf_python {

namespace py = pybind11;
namespace SMF = CGAL::Surface_mesh_fairing;

typedef std::variant<SMF::Kostliva_curvature_traits, SMF::Laplacian_curvature_traits> Curvature_traits;

/// What a call runs with: the engine's settings and the curvature step.
struct Run_settings
{
  SMF::internal::Engine_settings engine;
  Curvature_traits curvature;
};

/// A keyword argument that sets a value of `Run_settings`.
struct Setting_keyword
{
  const char* name;
  const char* named_parameter;  // what it sets in C++
  const char* doc;
  std::function<void(Run_settings&, const py::handle&)> set;
  std::function<py::object(const Run_settings&)> get;
};

/// `value` as a whole number >= 0.
inline std::size_t to_count(const char* name, const py::handle& value)
{
  if(!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
    throw py::type_error(std::string(name) + " must be an int, not " + std::string(py::str(value.get_type())));
  const long long n = value.cast<long long>();
  if(n < 0)
    throw py::value_error(std::string(name) + " must be >= 0, not " + std::to_string(n));
  return std::size_t(n);
}

inline double to_double(const char* name, const py::handle& value)
{
  if(!PyNumber_Check(value.ptr()) || py::isinstance<py::bool_>(value))
    throw py::type_error(std::string(name) + " must be a number, not " + std::string(py::str(value.get_type())));
  return value.cast<double>();
}

inline bool to_bool(const char* name, const py::handle& value)
{
  if(!py::isinstance<py::bool_>(value))
    throw py::type_error(std::string(name) + " must be True or False, not " + std::string(py::str(value.get_type())));
  return value.cast<bool>();
}

inline SMF::Fairing_schedule to_schedule(const py::handle& value)
{
  const auto t = py::reinterpret_borrow<py::object>(value);
  if(!py::isinstance<py::sequence>(t) || py::len(t) != 2)
    throw py::type_error("schedule must be a pair (curvature iterations, irregularity iterations)");
  const py::sequence s = t;
  return SMF::Fairing_schedule{to_count("schedule[0]", s[0]), to_count("schedule[1]", s[1])};
}

#define SMF_PYTHON_FIELD(member) [](const Run_settings& s) { return py::cast(s.engine.member); }

/// The keywords of the settings, with the named parameter each sets.
inline const std::vector<Setting_keyword>& setting_keywords()
{
  static const std::vector<Setting_keyword> k = {
      {"iterations", "number_of_iterations", "k_max, the maximal number of iterations",
       [](Run_settings& s, const py::handle& v) { s.engine.number_of_iterations = to_count("iterations", v); },
       SMF_PYTHON_FIELD(number_of_iterations)},
      {"curvature_rate", "curvature_diffusion_rate", "lambda of eq. (1) and (8), in (0, 1)",
       [](Run_settings& s, const py::handle& v) { s.engine.curvature_diffusion_rate = to_double("curvature_rate", v); },
       SMF_PYTHON_FIELD(curvature_diffusion_rate)},
      {"irregularity_rate", "irregularity_diffusion_rate", "lambda_u of eq. (7) and (13), in (0, 1)",
       [](Run_settings& s, const py::handle& v) {
         s.engine.irregularity_diffusion_rate = to_double("irregularity_rate", v);
       },
       SMF_PYTHON_FIELD(irregularity_diffusion_rate)},
      {"schedule", "fairing_schedule", "(c, i): c curvature iterations, then i irregularity iterations, a cycle",
       [](Run_settings& s, const py::handle& v) { s.engine.fairing_schedule = to_schedule(v); },
       [](const Run_settings& s) {
         return py::object(py::make_tuple(s.engine.fairing_schedule.curvature_iterations,
                                          s.engine.fairing_schedule.irregularity_iterations));
       }},
      {"min_move", "relative_minimal_average_move",
       "theta_mov in mean edge lengths: stop once the vertices move less on average over a cycle",
       [](Run_settings& s, const py::handle& v) { s.engine.relative_minimal_average_move = to_double("min_move", v); },
       SMF_PYTHON_FIELD(relative_minimal_average_move)},
      {"min_move_absolute", "minimal_average_move", "theta_mov in mesh units, instead of min_move",
       [](Run_settings& s, const py::handle& v) { s.engine.minimal_average_move = to_double("min_move_absolute", v); },
       SMF_PYTHON_FIELD(minimal_average_move)},
      {"min_decrease", "minimal_move_decrease",
       "stop once the average move fell by less than this fraction, in [0, 1), over the last 10 cycles",
       [](Run_settings& s, const py::handle& v) { s.engine.minimal_move_decrease = to_double("min_decrease", v); },
       SMF_PYTHON_FIELD(minimal_move_decrease)},
      {"safety", "use_safety_constraints", "shorten or undo the moves that would fold a face; False is the paper",
       [](Run_settings& s, const py::handle& v) { s.engine.use_safety_constraints = to_bool("safety", v); },
       SMF_PYTHON_FIELD(use_safety_constraints)},
      {"preserve_curve_area", "preserve_curve_area", "closed curves keep their enclosed vector area",
       [](Run_settings& s, const py::handle& v) { s.engine.preserve_curve_area = to_bool("preserve_curve_area", v); },
       SMF_PYTHON_FIELD(preserve_curve_area)},
      {"time_limit", "maximum_running_time", "seconds after which the fairing stops, checked after each iteration",
       [](Run_settings& s, const py::handle& v) { s.engine.maximum_running_time = to_double("time_limit", v); },
       SMF_PYTHON_FIELD(maximum_running_time)},
      {"measure_criteria", "measure_fairing_criteria", "fill statistics.criteria_before and criteria_after",
       [](Run_settings& s, const py::handle& v) { s.engine.measure_fairing_criteria = to_bool("measure_criteria", v); },
       SMF_PYTHON_FIELD(measure_fairing_criteria)},
      {"report_both_criteria", "report_both_criteria",
       "every report has H_avg and U_avg; True when a callback is given",
       [](Run_settings& s, const py::handle& v) {
         s.engine.report_both_criteria = to_bool("report_both_criteria", v);
       },
       SMF_PYTHON_FIELD(report_both_criteria)},
      {"store_estimates", "store_curvature_estimates", "keep step 2's curvature estimates for step 4 (faster)",
       [](Run_settings& s, const py::handle& v) { s.engine.store_curvature_estimates = to_bool("store_estimates", v); },
       SMF_PYTHON_FIELD(store_curvature_estimates)},
      {"normal_guidance", "use_normal_guidance",
       "fair the surface along a guided normal field that keeps sharp features (the cad preset's); off by "
       "default beside features",
       [](Run_settings& s, const py::handle& v) { s.engine.use_normal_guidance = to_bool("normal_guidance", v); },
       SMF_PYTHON_FIELD(use_normal_guidance)},
      {"normal_filter_sigma", "normal_filter_sigma", "sigma_r of the guided normal filter, positive",
       [](Run_settings& s, const py::handle& v) { s.engine.normal_filter_sigma = to_double("normal_filter_sigma", v); },
       SMF_PYTHON_FIELD(normal_filter_sigma)},
      // A new setting: one line here, {keyword, named parameter, description, setter, getter}.
  };
  return k;
}

#undef SMF_PYTHON_FIELD

/// A preset: its name and the settings of its pack in presets.h.
struct Preset
{
  const char* name;
  Run_settings settings;
};

template <typename NamedParameters>
Preset make_preset(const char* name, const NamedParameters& pack)
{
  namespace I = SMF::internal;
  return Preset{name, Run_settings{I::read_engine_settings(pack), I::read_fairing_policies(pack).curvature_traits}};
}

/// The presets of the manual's "Choosing a preset", in its order.
inline const std::vector<Preset>& presets()
{
  namespace P = SMF::presets;
  static const std::vector<Preset> p = {make_preset("paper", P::paper()), make_preset("noise", P::noise()),
                                        make_preset("regularity", P::regularity()),
                                        make_preset("accurate", P::accurate()), make_preset("cad", P::cad())};
  return p;
}

/// The settings of the preset `name` (None: the defaults).
/// \throws ValueError for an unknown name
inline Run_settings preset_settings(const py::handle& name)
{
  if(name.is_none())
    return presets().front().settings;
  const std::string n = py::str(name);
  std::string known;
  for(const Preset& p : presets())
  {
    if(n == p.name)
      return p.settings;
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw py::value_error("preset must be one of " + known + ", not '" + n + "'");
}

/// The presets as smf.presets shows them: name -> {keyword: value}.
inline py::dict presets_dict()
{
  py::dict all;
  for(const Preset& p : presets())
  {
    py::dict values;
    for(const Setting_keyword& k : setting_keywords())
      values[k.name] = k.get(p.settings);
    values["curvature_traits"] = p.settings.curvature.index() == 0 ? "Kostliva_curvature_traits"
                                                                  : "Laplacian_curvature_traits";
    all[p.name] = values;
  }
  return all;
}

/// Reads the setting keywords of `kwargs` into `s` and removes them; the rest is the caller's.
inline void read_setting_keywords(py::dict& kwargs, Run_settings& s)
{
  for(const Setting_keyword& k : setting_keywords())
    if(kwargs.contains(k.name))
    {
      const py::object v = kwargs[k.name];
      if(!v.is_none())
        k.set(s, v);
      PyDict_DelItemString(kwargs.ptr(), k.name);
    }
}

/// The docstring lines of the setting keywords, with their defaults.
inline std::string setting_keywords_doc()
{
  const Run_settings defaults = presets().front().settings;
  std::string d;
  for(const Setting_keyword& k : setting_keywords())
    d += std::string("    ") + k.name + "=" + std::string(py::repr(k.get(defaults))) + ": " + k.doc + " (C++ " +
         k.named_parameter + ")\n";
  return d;
}

} // namespace smf_python

#endif // SMF_PYTHON_KEYWORDS_H
