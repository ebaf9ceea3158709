// Small hand-built meshes shared by several module tests.
#pragma once
#include "mesh.h"

namespace sk::test {

// A planar 4×3 patch (z = 0, counter-clockwise from +z) mixing polygon kinds: quad 0 split into
// a triangle pair, quads 6 and 7 merged into a hexagon, the other quads kept.
Mesh make_planar_mixed_patch();

}  // namespace sk::test
