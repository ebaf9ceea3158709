// Tool settings declared once: each tool's table (name, type, default, accepted range, slider
// range, unit, help text, enum names) is what core validates against and what every front end
// reads — the CLI's options and --help, the GUI's widgets, the Python keyword defaults and stub,
// the Blender properties. An options struct's member defaults are read from its table.
#pragma once
#include <limits>
#include <span>
#include <string>

namespace sk {

// The max of a setting with no upper limit.
inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

enum class SettingType { integer, real, boolean, choice };

// One tool setting. Numbers (and a choice's index into its names) are held as doubles.
struct Setting {
  const char* name;    // Python keyword and settings key, e.g. "iterations"
  const char* option;  // CLI option ("--iterations"); for a boolean the flag that sets !fallback;
                       // "" when the CLI has none
  SettingType type;
  double fallback;            // the default
  double min, max;            // the accepted range, inclusive (see min_exclusive)
  double soft_min, soft_max;  // what a slider shows; typed values may go up to min/max
  const char* unit;           // "" when unitless
  const char* help;           // one line
  // The setting enters the tool's precompute (its matrix or factor): a change needs a new
  // solver (solver_cache.h). Others are solve-side: the same precompute serves every value.
  bool precompute = false;
  bool min_exclusive = false; // the range is (min, max]
  // choice: the enum's names, read from the enum's own table (name_of(i) for i < count).
  int choice_count = 0;
  const char* (*name_of)(int index) = nullptr;
};

// A tool's settings, in the order front ends list them.
struct SettingsTable {
  const char* tool;  // "bandage", "relax", "transfer", "symmetry", "brush"
  std::span<const Setting> settings;
};

// The named setting of the table; throws sk::Error naming the tool for an unknown name.
const Setting& find_setting(const SettingsTable& table, const std::string& name);

// "[0, 1]", "(0, 1]", ">= 0" (an infinite max), "1, 2 or 3" (a small integer range).
std::string setting_range_text(const Setting& setting);

// "" when `value` is in the setting's range, else "must be in [0, 1] (got 2)" (also for a
// non-finite value, or a fractional one for an integer).
std::string setting_problem(const Setting& setting, double value);
// Throws sk::Error(tool, "<name> must be in [0, 1] (got 2)") for a value setting_problem refuses.
void check_setting(const char* tool, const Setting& setting, double value);

// The default as front ends print it: "20", "0.5", "polygon", "true".
std::string setting_default_text(const Setting& setting);

}  // namespace sk
