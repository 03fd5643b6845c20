// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A small command-line parser: options from a table, each at most once,
// `--name VALUE` or `--name=VALUE`, then at most a given number of file
// names. The table also prints the options for --help.

#ifndef SMF_CLI_ARGUMENTS_H
#define SMF_CLI_ARGUMENTS_H

#include "errors.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <functional>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace smf_cli {

/// One option of the table.
struct Option
{
  /// The name with its dashes, e.g. `--iterations`.
  std::string name;
  /// What the value is, e.g. `N`; empty for an option without a value.
  std::string value_name;
  /// One line of help, with the default.
  std::string help;
  /// Takes the value (empty for an option without one); throws `Usage_error` if it is bad.
  std::function<void(const std::string&)> set;
};

/// An argument that starts with a dash, but not a negative number, which is
/// left to the number checks of its position ("-5 iterations" is a bad
/// count, not an unknown option).
inline bool is_option(const std::string& arg)
{
  return arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) && arg[1] != '.';
}

/// Applies the options of `argv` and returns the other arguments, at most
/// `max_positionals` of them (`positional_names` names them in the error).
/// `-h` is `--help`; after `--` every argument is a file name.
inline std::vector<std::string> parse_arguments(int argc, char* argv[], const std::vector<Option>& options,
                                                std::size_t max_positionals, const std::string& positional_names)
{
  std::vector<std::string> positionals;
  std::set<std::string> seen;
  bool only_positionals = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if(only_positionals || !is_option(arg))
    {
      if(positionals.size() == max_positionals)
        throw Usage_error("too many arguments: '" + arg + "' (expected at most " + positional_names + ")");
      positionals.push_back(arg);
      continue;
    }
    if(arg == "--")
    {
      only_positionals = true;
      continue;
    }
    const std::size_t equal = arg.find('=');
    const std::string name = arg == "-h" ? "--help" : arg.substr(0, equal);
    const auto option = std::find_if(options.begin(), options.end(), [&](const Option& o) { return o.name == name; });
    if(option == options.end())
      throw Usage_error("unknown option '" + name + "'");
    if(!seen.insert(name).second)
      throw Usage_error(name + " is given more than once");
    std::string value;
    if(option->value_name.empty())
    {
      if(equal != std::string::npos)
        throw Usage_error(name + " takes no value");
    }
    else if(equal != std::string::npos)
      value = arg.substr(equal + 1);
    else if(i + 1 < argc && !is_option(argv[i + 1]))
      value = argv[++i];
    else
      throw Usage_error(name + " needs a value " + option->value_name);
    option->set(value);
  }
  return positionals;
}

/// Prints the options of the table, their help wrapped to 100 columns.
inline void print_options(std::ostream& os, const std::vector<Option>& options)
{
  const std::size_t indent = 27, width = 100;
  for(const Option& o : options)
  {
    const std::string head = o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    os << "  " << std::left << std::setw(int(indent - 3)) << head << " ";
    std::istringstream words(o.help);
    std::size_t column = indent;
    for(std::string word; words >> word; column += word.size())
    {
      if(column > indent && column + 1 + word.size() > width)
      {
        os << "\n" << std::string(indent, ' ');
        column = indent;
      }
      if(column > indent)
      {
        os << ' ';
        ++column;
      }
      os << word;
    }
    os << "\n";
  }
}

} // namespace smf_cli

#endif // SMF_CLI_ARGUMENTS_H
