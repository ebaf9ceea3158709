// sculptkit.tool_settings(): the core's settings tables (core/tools/tool_settings.h) for
// scripts and the Blender add-on, and the keyword arguments and signature lines the tool
// bindings take from them, so each default is written once, in core.
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>

#include "app/python/bindings.h"
#include "core/tools/tool_settings.h"

namespace sk::python {
namespace {

const char* type_name(SettingType type) {
  switch (type) {
    case SettingType::integer: return "int";
    case SettingType::real: return "float";
    case SettingType::boolean: return "bool";
    case SettingType::choice: break;
  }
  return "str";
}

// A bound as Python sees it: float('inf') for an open end.
py::object bound(double x) { return py::float_(x); }

py::dict setting_dict(const Setting& s) {
  py::dict d;
  d["name"] = s.name;
  d["type"] = type_name(s.type);
  d["default"] = setting_default(s);
  d["min"] = bound(s.min);
  d["max"] = bound(s.max);
  d["min_exclusive"] = s.min_exclusive;
  d["soft_min"] = bound(s.soft_min);
  d["soft_max"] = bound(s.soft_max);
  d["unit"] = s.unit;
  d["help"] = s.help;
  py::list choices;
  for (int i = 0; i < s.choice_count; ++i) choices.append(s.name_of(i));
  d["choices"] = choices;
  d["cli_option"] = s.option;
  return d;
}

py::dict tool_settings() {
  py::dict tables;
  for (const SettingsTable& table : all_settings_tables()) {
    py::list settings;
    for (const Setting& s : table.settings) settings.append(setting_dict(s));
    tables[table.tool] = settings;
  }
  return tables;
}

}  // namespace

py::object setting_default(const Setting& s) {
  switch (s.type) {
    case SettingType::integer: return py::int_(static_cast<long>(s.fallback));
    case SettingType::real: return py::float_(s.fallback);
    case SettingType::boolean: return py::bool_(s.fallback != 0);
    case SettingType::choice: break;
  }
  return py::str(s.name_of(static_cast<int>(s.fallback)));
}

py::arg_v setting_arg(const Setting& s) { return py::arg(s.name) = setting_default(s); }

std::string keyword_list(std::span<const Setting> settings) {
  std::string out;
  for (const Setting& s : settings)
    out.append(", ").append(s.name).append("=").append(py::repr(setting_default(s)).cast<std::string>());
  return out;
}

void bind_settings(py::module_& m) {
  m.def("tool_settings", &tool_settings,
        "tool_settings() -> dict\n\n"
        "Every tool's settings, {tool: [setting, ...]} for 'bandage', 'relax', 'transfer', "
        "'symmetry' and 'brush': each a dict with name, type ('int', 'float', 'bool', 'str'), "
        "default, min, max (inclusive; min_exclusive for (min, max]), soft_min, soft_max (a "
        "slider's range), unit, help, choices (a 'str' setting's names) and cli_option. The "
        "keyword defaults of Bandage, Relax.relax and TransferTarget.transfer are these.");
}

}  // namespace sk::python
