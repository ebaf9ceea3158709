// Bandage's settings table: every default and range of BandageOptions, written once.
#pragma once
#include "core/geometry/laplacian.h"
#include "core/base/settings.h"

namespace sk::bandage_settings {
using enum SettingType;
inline constexpr Setting power{"power", "--power", integer, 2, 1, 3, 1, 3, "",
                               "1 membrane, 2 thin plate, 3 minimal variation", true};
inline constexpr Setting laplacian{
    "laplacian", "--laplacian", choice, 0, 0, 1, 0, 1, "",
    "polygon (Bunge et al. 2020) or uniform (graph Laplacian)", true, false, 2,
    [](int i) { return laplacian_kind_name(static_cast<LaplacianKind>(i)); }};
inline constexpr Setting keep_volume{
    "keep_volume", "--keep-volume", boolean, 0, 0, 1, 0, 1, "",
    "inflate the fill smoothly until every closed part it touches has its rest volume again"};
}  // namespace sk::bandage_settings

namespace sk {
inline constexpr Setting kBandageSettings[] = {bandage_settings::power, bandage_settings::laplacian,
                                               bandage_settings::keep_volume};
}  // namespace sk
