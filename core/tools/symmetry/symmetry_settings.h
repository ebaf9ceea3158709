// The symmetry tools' settings table: the defaults and ranges of SymmetryMapOptions and of the
// split falloff, written once.
#pragma once
#include <string>

#include "core/base/settings.h"

namespace sk {

enum class SymmetryMatch { position, topology };
SymmetryMatch parse_symmetry_match(const std::string& name, const std::string& where);
const char* symmetry_match_name(SymmetryMatch match);

namespace symmetry_settings {
using enum SettingType;
inline constexpr Setting by{
    "by", "--by", choice, 1, 0, 1, 0, 1, "",
    "topology: grow the map over ordered 1-rings from positional seeds; position: mirror images only",
    true, false, 2, [](int i) { return symmetry_match_name(static_cast<SymmetryMatch>(i)); }};
inline constexpr Setting tolerance{"tolerance", "--tolerance", real, 1e-3, 0, kUnbounded, 1e-5, 1e-2,
                                   "of the bounding-box diagonal", "position match distance", true, true};
// The split falloff width in scene units; its default is this fraction of the rest's extent
// across the plane (split_width_fraction).
inline constexpr Setting width{"width", "--width", real, kUnbounded, 0, kUnbounded, 0, kUnbounded,
                               "scene units", "split falloff width across the plane"};
inline constexpr double split_width_fraction = 0.1;
}  // namespace symmetry_settings

inline constexpr Setting kSymmetrySettings[] = {symmetry_settings::by, symmetry_settings::tolerance,
                                                symmetry_settings::width};

}  // namespace sk
