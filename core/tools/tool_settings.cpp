#include "core/tools/tool_settings.h"

#include "core/mesh/brush_settings.h"
#include "core/tools/bandage/bandage_settings.h"
#include "core/tools/relax/relax_settings.h"
#include "core/tools/symmetry/symmetry_settings.h"
#include "core/tools/transfer/transfer_settings.h"

namespace sk {

std::span<const SettingsTable> all_settings_tables() {
  static const SettingsTable tables[] = {
      {"bandage", kBandageSettings}, {"relax", kRelaxSettings}, {"transfer", kTransferSettings},
      {"symmetry", kSymmetrySettings}, {"brush", kBrushSettings}};
  return tables;
}

}  // namespace sk
