// Writes the ICT face at production size for the GUI tests: the neutral and one expression OBJ,
// linearly subdivided LEVELS times (26,719 → 106,117 → 422,121 vertices), as one glTF whose morph
// target is the expression (named after its file).
// Usage: sk_subdivided_face NEUTRAL.obj EXPRESSION.obj LEVELS OUT.glb
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "core/io/io.h"
#include "tests/support/baselines/subdivide.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: sk_subdivided_face NEUTRAL.obj EXPRESSION.obj LEVELS OUT.glb\n");
    return 2;
  }
  try {
    sk::Document doc = sk::load_sculpt_set(argv[1], {argv[2]});
    for (int level = 0; level < std::stoi(argv[3]); ++level) {
      const sk::Subdivision sub = sk::subdivide_polygons(*doc.topology);
      doc.topology = sub.topology;
      const std::vector<sk::Positions> shapes = sk::sculpt_shapes(doc);
      doc.rest = sk::subdivide_positions(sub, doc.rest);
      for (size_t s = 0; s < shapes.size(); ++s)
        doc.sculpts[s].shape = sk::SculptShape(doc.rest, sk::subdivide_positions(sub, shapes[s]));
    }
    doc.obj.reset();
    sk::save_document(doc, argv[4]);
    std::printf("%d vertices\n", doc.num_vertices());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sk_subdivided_face: error: %s\n", e.what());
    return 1;
  }
}
