// Every tool's settings table in one list, for the front ends that enumerate them (the Python
// module's tool_settings(), and through it the Blender add-on and the stub test).
#pragma once
#include <span>

#include "core/base/settings.h"

namespace sk {

// Bandage, Relax, Transfer, Symmetry and the selection brush, in that order.
std::span<const SettingsTable> all_settings_tables();

}  // namespace sk
