// The settings tables: their ranges and messages (core/base/settings.h), and that every table of
// core/tools/tool_settings.h is self-consistent and is what the options structs default to.
#include "core/base/settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/base/error.h"
#include "core/mesh/brush_settings.h"
#include "core/tools/bandage/bandage.h"
#include "core/tools/relax/relax.h"
#include "core/tools/symmetry/symmetry_map.h"
#include "core/tools/tool_settings.h"
#include "core/tools/transfer/transfer.h"

namespace sk {
namespace {

std::string problem_of(const char* tool, const Setting& s, double value) {
  try {
    check_setting(tool, s, value);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Settings, RangesAreCheckedWithOneLineNamingTheSetting) {
  EXPECT_EQ(problem_of("relax", relax_settings::alpha, 2), "relax: alpha must be in [0, 1] (got 2)");
  EXPECT_EQ(problem_of("relax", relax_settings::step, 0), "relax: step must be in (0, 1] (got 0)");
  EXPECT_EQ(problem_of("relax", relax_settings::step, 1), "");
  EXPECT_EQ(problem_of("bandage", bandage_settings::power, 4),
            "bandage: power must be 1, 2 or 3 (got 4)");
  EXPECT_EQ(problem_of("bandage", bandage_settings::power, 2.5),
            "bandage: power must be 1, 2 or 3 (got 2.5)");
  EXPECT_EQ(problem_of("relax", relax_settings::implicit_steps, -1),
            "relax: implicit_steps must be >= 0 (got -1)");
  EXPECT_EQ(problem_of("symmetry", symmetry_settings::tolerance, 0),
            "symmetry: tolerance must be > 0 (got 0)");
  EXPECT_NE(problem_of("relax", relax_settings::alpha, std::nan("")), "");
  EXPECT_EQ(setting_default_text(bandage_settings::laplacian), "polygon");
  EXPECT_EQ(setting_default_text(relax_settings::pin_border), "true");
  EXPECT_EQ(setting_default_text(relax_settings::step), "0.5");
}

// Every table: unique names, a default the table accepts (or a computed one), a slider range
// inside the accepted range, and choice names that the enum round-trips.
TEST(Settings, EveryTableIsSelfConsistent) {
  std::set<std::string> tools;
  for (const SettingsTable& table : all_settings_tables()) {
    EXPECT_TRUE(tools.insert(table.tool).second) << table.tool;
    std::set<std::string> names;
    for (const Setting& s : table.settings) {
      SCOPED_TRACE(std::string(table.tool) + " " + s.name);
      EXPECT_TRUE(names.insert(s.name).second);
      EXPECT_FALSE(std::string(s.help).empty());
      if (std::isfinite(s.fallback)) {
        EXPECT_EQ(setting_problem(s, s.fallback), "");
      }
      EXPECT_LE(s.min, s.soft_min);
      EXPECT_LE(s.soft_min, s.soft_max);
      EXPECT_LE(s.soft_max, s.max);
      EXPECT_EQ(s.type == SettingType::choice, s.name_of != nullptr);
      for (int i = 0; i < s.choice_count; ++i) EXPECT_STRNE(s.name_of(i), "?");
      if (s.type == SettingType::choice) {
        EXPECT_EQ(s.max + 1, s.choice_count);
      }
    }
  }
  EXPECT_EQ(tools, (std::set<std::string>{"bandage", "relax", "transfer", "symmetry", "brush"}));
}

// The options structs take their defaults from the tables (read back through find_setting, a
// second path to the same numbers).
TEST(Settings, OptionsDefaultToTheirTables) {
  auto fallback = [](const char* tool, const char* name) {
    for (const SettingsTable& table : all_settings_tables())
      if (std::string(table.tool) == tool) return find_setting(table, name).fallback;
    ADD_FAILURE() << tool;
    return 0.0;
  };
  const BandageOptions b;
  EXPECT_EQ(b.power, fallback("bandage", "power"));
  EXPECT_EQ(static_cast<double>(b.laplacian), fallback("bandage", "laplacian"));
  EXPECT_EQ(b.keep_volume, fallback("bandage", "keep_volume") != 0);
  const RelaxOptions r;
  EXPECT_EQ(r.iterations, fallback("relax", "iterations"));
  EXPECT_EQ(r.step, fallback("relax", "step"));
  EXPECT_EQ(r.alpha, fallback("relax", "alpha"));
  EXPECT_EQ(r.volume, fallback("relax", "volume"));
  EXPECT_EQ(r.pin_border, fallback("relax", "pin_border") != 0);
  EXPECT_EQ(static_cast<double>(r.solver), fallback("relax", "solver"));
  EXPECT_EQ(r.implicit_steps, fallback("relax", "implicit_steps"));
  EXPECT_EQ(r.rotation_interval, fallback("relax", "rotation_interval"));
  const TransferOptions t;
  EXPECT_EQ(static_cast<double>(t.method), fallback("transfer", "method"));
  EXPECT_EQ(t.static_tolerance, fallback("transfer", "static_tolerance"));
  EXPECT_EQ(t.hold_static_vertices, fallback("transfer", "hold_static_vertices") != 0);
  EXPECT_EQ(t.sculpts_per_solve, fallback("transfer", "sculpts_per_solve"));
  const SymmetryMapOptions m;
  EXPECT_EQ(static_cast<double>(m.match), fallback("symmetry", "by"));
  EXPECT_EQ(m.tolerance, fallback("symmetry", "tolerance"));
  EXPECT_THROW(fallback("relax", "speed"), Error);
}

// What core accepts is the table's range: the Relax and Transfer entry points refuse a value
// just outside it and take the limit itself.
TEST(Settings, CoreValidatesAgainstTheTable) {
  RelaxOptions r;
  r.iterations = static_cast<int>(relax_settings::iterations.max);
  EXPECT_NO_THROW(check_relax_options(r));
  r.iterations += 1;
  EXPECT_THROW(check_relax_options(r), Error);
  r = {};
  r.volume = -0.01;
  try {
    check_relax_options(r);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "relax: volume must be in [0, 1] (got -0.01)");
  }
}

}  // namespace
}  // namespace sk
