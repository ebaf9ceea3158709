#include "app/cli/tool_options.h"

namespace sk::cli {
namespace {

// The value word of an option's help line: "N", "X", "polygon|uniform", "" for a flag.
std::string value_word(const Setting& s) {
  switch (s.type) {
    case SettingType::integer: return "N";
    case SettingType::real: return "X";
    case SettingType::boolean: return "";
    case SettingType::choice: break;
  }
  std::string names;
  for (int i = 0; i < s.choice_count; ++i) names.append(i ? "|" : "").append(s.name_of(i));
  return names;
}

// What follows the help text: "(1, 2 or 3; default 2)", "(default polygon)", "" for a flag.
std::string range_note(const Setting& s) {
  if (s.type == SettingType::boolean) return "";
  std::string note = " (";
  if (s.type != SettingType::choice) note.append(setting_range_text(s)).append("; ");
  if (std::string unit = s.unit; !unit.empty()) note.append(unit).append("; ");
  return note.append("default ").append(setting_default_text(s)).append(")");
}

// `text` after a `width`-column lead, wrapped at 96 columns.
std::string wrapped(std::string lead, const std::string& text, size_t width) {
  std::string out;
  size_t column = lead.size();
  if (column >= width) {
    out = lead + "\n";
    lead.clear();
    column = 0;
  }
  out += lead + std::string(width - column, ' ');
  column = width;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (column > width && column + 1 + word.size() > 96) {
      out += "\n" + std::string(width, ' ');
      column = width;
    }
    if (column > width) out += ' ', ++column;
    out += word;
    column += word.size();
    start = end + 1;
  }
  return out + "\n";
}

}  // namespace

double setting_option(Args& args, const Setting& s) {
  if (s.type == SettingType::boolean) return args.flag(s.option) ? s.fallback == 0 : s.fallback;
  const double value = s.type == SettingType::integer
                           ? args.integer(s.option, static_cast<int>(s.fallback))
                           : args.number(s.option, s.fallback);
  if (value == s.fallback) return value;  // absent (a computed default is no number in range)
  if (const std::string problem = setting_problem(s, value); !problem.empty())
    throw UsageError(s.option + (" " + problem));
  return value;
}

std::string settings_usage(std::span<const Setting> settings) {
  std::string out;
  for (const Setting& s : settings) {
    if (*s.option == '\0') continue;
    const std::string word = value_word(s);
    const std::string help = (s.type == SettingType::boolean && s.fallback != 0 ? "do not " : "") +
                             std::string(s.help) + range_note(s);
    out += wrapped("  " + std::string(s.option) + (word.empty() ? "" : " " + word), help, 20);
  }
  return out;
}

}  // namespace sk::cli
