// Sculpt Transfer's settings table: every default and range of TransferOptions, written once.
#pragma once
#include <string>

#include "core/base/settings.h"

namespace sk {

enum class TransferMethod { pixar, sp04 };

// "pixar" / "sp04"; throws sk::Error naming `where` for anything else.
TransferMethod parse_transfer_method(const std::string& name, const std::string& where);
const char* transfer_method_name(TransferMethod method);

namespace transfer_settings {
using enum SettingType;
inline constexpr Setting method{
    "method", "--method", choice, 0, 0, 1, 0, 1, "",
    "pixar: rest-aligned F = R F_bar R^T; sp04: Sumner-Popovic 2004, ignores the target's orientation",
    false, false, 2, [](int i) { return transfer_method_name(static_cast<TransferMethod>(i)); }};
inline constexpr Setting mask{"mask", "", real, 1, 0, 1, 0, 1, "",
                              "per-target-vertex weight blending the result with the target rest"};
inline constexpr Setting hold_static_vertices{
    "hold_static_vertices", "--anchor-static", boolean, 1, 0, 1, 0, 1, "",
    "hold the vertices a sculpt leaves in place exactly at the target rest"};
inline constexpr Setting static_tolerance{
    "static_tolerance", "", real, 1e-9, -kUnbounded, kUnbounded, 0, 1e-6,
    "of the source's diagonal", "a source vertex moving at most this is static (negative: none is)"};
inline constexpr Setting sculpts_per_solve{"sculpts_per_solve", "", integer, 32, 1, kUnbounded, 1, 64,
                                           "", "sculpts back-substituted per pass"};
inline constexpr Setting threads{"threads", "", integer, 0, 0, kUnbounded, 0, 16, "",
                                 "face and vertex loops, 0 = one per core"};
}  // namespace transfer_settings

inline constexpr Setting kTransferSettings[] = {
    transfer_settings::method, transfer_settings::mask, transfer_settings::hold_static_vertices,
    transfer_settings::static_tolerance, transfer_settings::sculpts_per_solve,
    transfer_settings::threads};

}  // namespace sk
