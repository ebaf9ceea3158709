// Relax's settings table: every default and range of RelaxOptions, written once.
#pragma once
#include <string>

#include "core/base/settings.h"

namespace sk {

enum class RelaxSolver { explicit_sweeps, implicit_local_global };

// "explicit" / "implicit"; throws sk::Error naming `where` for anything else.
RelaxSolver parse_relax_solver(const std::string& name, const std::string& where);
const char* relax_solver_name(RelaxSolver solver);

namespace relax_settings {
using enum SettingType;
inline constexpr Setting iterations{"iterations", "--iterations", integer, 20, 0, 1000, 1, 200, "sweeps",
                                    "explicit sweeps"};
inline constexpr Setting step{"step", "--step", real, 0.5, 0, 1, 0.05, 1, "", "step per sweep",
                              false, true};
inline constexpr Setting alpha{"alpha", "--alpha", real, 1, 0, 1, 0, 1, "",
                               "rest influence: 1 restores rest detail, 0 is span-aware smoothing"};
inline constexpr Setting volume{"volume", "--volume", real, 0, 0, 1, 0, 1, "",
                                "blend of the surface-constrained step that keeps volume"};
inline constexpr Setting solver{
    "solver", "--solver", choice, 0, 0, 1, 0, 1, "",
    "explicit: Jacobi sweeps, best against noise; implicit: converged local/global solve, best "
    "for slid edge loops and large deformations (ignores iterations, step, volume)",
    false, false, 2, [](int i) { return relax_solver_name(static_cast<RelaxSolver>(i)); }};
inline constexpr Setting pin_border{"pin_border", "--free-border", boolean, 1, 0, 1, 0, 1, "",
                                    "hold selected vertices next to unselected ones"};
inline constexpr Setting implicit_steps{"implicit_steps", "", integer, 2, 0, kUnbounded, 1, 3, "",
                                        "local/global rounds of the implicit solver"};
inline constexpr Setting rotation_interval{"rotation_interval", "", integer, 4, 0, kUnbounded, 1, 8,
                                           "sweeps", "explicit: re-fit the rotations every this many sweeps (0 as 1)"};
inline constexpr Setting threads{"threads", "", integer, 0, 0, kUnbounded, 0, 16, "",
                                 "explicit: worker threads, 0 = one per core"};
}  // namespace relax_settings

// In the order of Relax.relax's Python keywords.
inline constexpr Setting kRelaxSettings[] = {
    relax_settings::iterations,     relax_settings::step,   relax_settings::alpha,
    relax_settings::volume,         relax_settings::pin_border, relax_settings::solver,
    relax_settings::implicit_steps, relax_settings::rotation_interval, relax_settings::threads};

}  // namespace sk
