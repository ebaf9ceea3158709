// The CLI side of the core's tool settings tables: an option's value read and range-checked
// from its Setting, and the --help lines of a table.
#pragma once
#include <span>
#include <string>

#include "app/common/args.h"
#include "core/base/settings.h"

namespace sk::cli {

// Inputs: the arguments and a number or boolean setting with a CLI option. Output: the option's
// value (its default when absent; for a boolean, !default when the flag is given). A value
// outside the setting's range is a UsageError, e.g. "--alpha must be in [0, 1] (got 2)".
double setting_option(Args& args, const Setting& setting);

// A choice setting's value read by the core parse_<enum>(name, where), its default when absent.
template <class Parse>
auto choice_option(Args& args, const Setting& setting, Parse parse) {
  return enum_option(args, setting.option, setting_default_text(setting), parse);
}

// The --help lines of the settings that have a CLI option: option, value, help, range, default.
std::string settings_usage(std::span<const Setting> settings);

}  // namespace sk::cli
