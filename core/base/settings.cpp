#include "core/base/settings.h"

#include <cmath>
#include <cstdio>

#include "core/base/error.h"

namespace sk {
namespace {

std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

bool in_range(const Setting& s, double value) {
  if (!std::isfinite(value)) return false;
  if (s.type == SettingType::integer && value != std::floor(value)) return false;
  const bool above = s.min_exclusive ? value > s.min : value >= s.min;
  return above && value <= s.max;
}

}  // namespace

const Setting& find_setting(const SettingsTable& table, const std::string& name) {
  for (const Setting& s : table.settings)
    if (name == s.name) return s;
  throw Error(table.tool, "has no setting '" + name + "'");
}

std::string setting_range_text(const Setting& s) {
  std::string text;
  if (s.type == SettingType::integer && std::isfinite(s.max) && s.max - s.min <= 2) {
    for (double v = s.min; v <= s.max; ++v) {
      if (v != s.min) text.append(v == s.max ? " or " : ", ");
      text.append(number_text(v));
    }
  } else if (!std::isfinite(s.max)) {
    text.append(s.min_exclusive ? "> " : ">= ").append(number_text(s.min));
  } else {
    text.append(s.min_exclusive ? "(" : "[").append(number_text(s.min));
    text.append(", ").append(number_text(s.max)).append("]");
  }
  return text;
}

std::string setting_problem(const Setting& s, double value) {
  if (in_range(s, value)) return "";
  const std::string range = setting_range_text(s);
  std::string problem = range[0] == '[' || range[0] == '(' ? "must be in " : "must be ";
  return problem.append(range).append(" (got ").append(number_text(value)).append(")");
}

void check_setting(const char* tool, const Setting& s, double value) {
  const std::string problem = setting_problem(s, value);
  if (!problem.empty()) throw Error(tool, std::string(s.name).append(" ").append(problem));
}

std::string setting_default_text(const Setting& s) {
  switch (s.type) {
    case SettingType::boolean: return s.fallback != 0 ? "true" : "false";
    case SettingType::choice: return s.name_of(static_cast<int>(s.fallback));
    case SettingType::integer:
    case SettingType::real: break;
  }
  return std::isfinite(s.fallback) ? number_text(s.fallback) : "computed";
}

}  // namespace sk
