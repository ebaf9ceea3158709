// The selection brush's settings table: radius, strength and falloff, written once (the app's
// BrushController and its panel read it).
#pragma once
#include "core/base/settings.h"
#include "core/mesh/selection_ops.h"

namespace sk::brush_settings {
using enum SettingType;
inline constexpr Setting radius_px{"radius_px", "", real, 40, 3, 600, 3, 600, "px",
                                   "brush radius on screen"};
inline constexpr Setting strength{"strength", "", real, 0.6, 0, 1, 0.01, 1, "",
                                  "weight a dab adds at its centre"};
inline constexpr Setting falloff{"falloff", "", choice, 0, 0, 2, 0, 2, "", "weight across the dab",
                                 false, false, 3, [](int i) { return falloff_name(static_cast<Falloff>(i)); }};
}  // namespace sk::brush_settings

namespace sk {
inline constexpr Setting kBrushSettings[] = {brush_settings::radius_px, brush_settings::strength,
                                             brush_settings::falloff};
}  // namespace sk
