# Blender round trips, label "blender": Blender 3.4 is the real glTF client.
#  (a) Blender builds and exports a quad grid with shape keys; sculptkit must load it.
#  (b) sculptkit writes morph targets; Blender imports them and checks names and positions.
# Three Blender-free steps and two Blender runs, ordered by fixtures.
if(NOT SK_BLENDER)
  message(STATUS "blender not found: Blender round-trip tests are not registered")
  return()
endif()

set(SK_BLENDER_DIR ${CMAKE_BINARY_DIR}/blender-roundtrip)

add_test(NAME blender_prepare
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SK_BLENDER_DIR})
set_tests_properties(blender_prepare PROPERTIES FIXTURES_SETUP blender_dir LABELS blender)

add_test(NAME blender_a_export
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/export_quad_grid.py
          -- ${SK_BLENDER_DIR}/blender_grid.glb)
set_tests_properties(blender_a_export PROPERTIES
  FIXTURES_REQUIRED blender_dir FIXTURES_SETUP blender_grid LABELS blender TIMEOUT 300)

add_test(NAME blender_a_sculptkit_loads
  COMMAND test_io_gltf --gtest_filter=Blender.ExportedQuadGridLoadsWithQuadsAndShapeKeys)
set_tests_properties(blender_a_sculptkit_loads PROPERTIES
  FIXTURES_REQUIRED blender_grid LABELS blender
  ENVIRONMENT SK_BLENDER_GRID=${SK_BLENDER_DIR}/blender_grid.glb
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")

add_test(NAME blender_a_cli_info
  COMMAND $<TARGET_FILE:sculptkit-cli> info ${SK_BLENDER_DIR}/blender_grid.glb)
set_tests_properties(blender_a_cli_info PROPERTIES
  FIXTURES_REQUIRED blender_grid LABELS blender
  PASS_REGULAR_EXPRESSION "faces: +30 \\(30 quads, 0 triangles, 0 n-gons\\)")

add_test(NAME blender_b_sculptkit_writes
  COMMAND test_io_gltf --gtest_filter=Blender.WriteMorphTargetFilesForImport)
set_tests_properties(blender_b_sculptkit_writes PROPERTIES
  FIXTURES_REQUIRED "blender_dir;blender_grid" FIXTURES_SETUP blender_written LABELS blender
  ENVIRONMENT "SK_BLENDER_OUT=${SK_BLENDER_DIR};SK_BLENDER_GRID=${SK_BLENDER_DIR}/blender_grid.glb"
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")

add_test(NAME blender_b_import_check
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/import_check.py
          -- ${SK_BLENDER_DIR}/dense.glb ${SK_BLENDER_DIR}/sparse.gltf ${SK_BLENDER_DIR}/edited.glb)
set_tests_properties(blender_b_import_check PROPERTIES
  FIXTURES_REQUIRED blender_written LABELS blender TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback|Error:")
