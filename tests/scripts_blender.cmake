# Blender round trips, label "blender": Blender 3.4 is the real glTF client.
#  (a) Blender builds and exports a quad grid with shape keys; sculptkit must load it.
#  (b) sculptkit writes morph targets; Blender imports them and checks names and positions.
#  (c) a character scene: world space, instances, per-mesh keys (see below).
#  (d) an OBJ sculpt set packed to glTF: keys, UVs and material slots in Blender.
#  (e) a corrective made in pose: a Blender-made skinned arm bandaged at its bent frame (below).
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
  COMMAND test_gltf --gtest_filter=Blender.ExportedQuadGridLoadsWithQuadsAndShapeKeys)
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
  COMMAND test_gltf --gtest_filter=Blender.WriteMorphTargetFilesForImport)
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

# (c) A character scene (parenting, rotation, non-uniform scale, a linked duplicate mirrored by a
# negative scale, UVs, materials, keys on some objects only) built and exported by Blender;
# sculptkit's info, bandage, relax and transfer run on it through the CLI, and Blender checks
# every output against its own export in world space (tests/blender/scene_check.py). The
# selection sphere is the back of the body in glTF axes; Blender gets it in its own (x, −z, y).
set(SK_SCENE ${SK_BLENDER_DIR}/scene.glb)
set(SK_SCENE_TARGET ${SK_BLENDER_DIR}/scene_target.glb)
set(SK_SCENE_SELECT sphere:-0.32,1.8,-0.554,0.6)
set(SK_SCENE_SELECT_BLENDER -0.32 0.554 1.8 0.6)
add_test(NAME blender_c_scene_export
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/export_scene.py
          -- ${SK_SCENE} ${SK_SCENE_TARGET})
set_tests_properties(blender_c_scene_export PROPERTIES
  FIXTURES_REQUIRED blender_dir FIXTURES_SETUP blender_scene LABELS blender TIMEOUT 300)

add_test(NAME blender_c_scene_info
  COMMAND $<TARGET_FILE:sculptkit-cli> info ${SK_SCENE})
set_tests_properties(blender_c_scene_info PROPERTIES
  FIXTURES_REQUIRED blender_scene LABELS blender
  PASS_REGULAR_EXPRESSION "parts: +4\n  Body  mesh BodyMesh  114 vertices.*\n  EyeL  mesh EyeMesh  42 vertices .*\n  EyeR  mesh EyeMesh  42 vertices \\(mirrored\\).*\n  Hat  mesh HatMesh .*  Smile  max displacement [0-9.]+  on: BodyMesh\n  Puff  max displacement [0-9.]+  on: BodyMesh\n  Blink  max displacement [0-9.]+  on: EyeMesh\n")

add_test(NAME blender_c_scene_bandage
  COMMAND $<TARGET_FILE:sculptkit-cli> bandage --mesh ${SK_SCENE} -o ${SK_BLENDER_DIR}/scene_bandaged.glb
          --select ${SK_SCENE_SELECT} --sculpt Smile)
add_test(NAME blender_c_scene_relax
  COMMAND $<TARGET_FILE:sculptkit-cli> relax --rest ${SK_SCENE} --mesh ${SK_SCENE}
          -o ${SK_BLENDER_DIR}/scene_relaxed.glb --select ${SK_SCENE_SELECT} --sculpt Smile --free-border)
# Transfer of the body's keys (checked in Blender below).
add_test(NAME blender_c_scene_transfer
  COMMAND $<TARGET_FILE:sculptkit-cli> transfer --source ${SK_SCENE} --target ${SK_SCENE_TARGET}
          -o ${SK_BLENDER_DIR}/scene_transferred.glb --only Smile,Puff)
# Every key: each part of the target is a similarity of the source's, so the rest-aligned
# transfer is exact on every part, also on the eyes (a triangle mesh, which must not be read as
# quads) and on the mirrored instance of their shared mesh; both instances then get the same
# edit and the write has nothing to warn about.
add_test(NAME blender_c_scene_transfer_all
  COMMAND $<TARGET_FILE:sculptkit-cli> transfer --source ${SK_SCENE} --target ${SK_SCENE_TARGET}
          -o ${SK_BLENDER_DIR}/scene_transferred_all.glb)
set_tests_properties(blender_c_scene_transfer_all PROPERTIES
  FIXTURES_REQUIRED blender_scene FIXTURES_SETUP blender_scene_all LABELS blender
  FAIL_REGULAR_EXPRESSION "warning")
add_test(NAME blender_c_scene_transfer_all_exact
  COMMAND $<TARGET_FILE:sculptkit-cli> compare ${SK_BLENDER_DIR}/scene_transferred_all.glb
          ${SK_SCENE_TARGET} --sculpt Blink)
set_tests_properties(blender_c_scene_transfer_all_exact PROPERTIES
  FIXTURES_REQUIRED blender_scene_all LABELS blender
  PASS_REGULAR_EXPRESSION "max: [^\n]*\\(relative ([0-9.]+e-(0[7-9]|[1-9][0-9])|0\\.000e\\+00)\\)")
# sp04 ignores each instance's orientation, so the eyes' two instances (one mirrored) get
# different edits; one mesh holds one shape, so the write keeps the first instance's edit and
# warns in one line naming the file (printed only after the file is written).
add_test(NAME blender_c_scene_transfer_shared
  COMMAND $<TARGET_FILE:sculptkit-cli> transfer --source ${SK_SCENE} --target ${SK_SCENE_TARGET}
          -o ${SK_BLENDER_DIR}/scene_transferred_sp04.glb --method sp04)
set_tests_properties(blender_c_scene_transfer_shared PROPERTIES
  FIXTURES_REQUIRED blender_scene LABELS blender
  PASS_REGULAR_EXPRESSION "sculptkit-cli: warning: [^\n]*scene_transferred_sp04\\.glb: mesh 'EyeMesh' is shared by 'EyeL' and 'EyeR', edited differently in 'Blink' [^\n]*; wrote the first instance's edit \\('EyeL'\\)")
set_tests_properties(blender_c_scene_bandage blender_c_scene_relax blender_c_scene_transfer PROPERTIES
  FIXTURES_REQUIRED blender_scene FIXTURES_SETUP blender_scene_edited LABELS blender)

add_test(NAME blender_c_scene_check_bandage
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/scene_check.py
          -- ${SK_SCENE} ${SK_BLENDER_DIR}/scene_bandaged.glb edit Smile ${SK_SCENE_SELECT_BLENDER})
add_test(NAME blender_c_scene_check_relax
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/scene_check.py
          -- ${SK_SCENE} ${SK_BLENDER_DIR}/scene_relaxed.glb edit Smile ${SK_SCENE_SELECT_BLENDER})
add_test(NAME blender_c_scene_check_transfer
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/scene_check.py
          -- ${SK_SCENE_TARGET} ${SK_BLENDER_DIR}/scene_transferred.glb transfer Body=Smile,Puff)
set_tests_properties(blender_c_scene_check_bandage blender_c_scene_check_relax blender_c_scene_check_transfer
  PROPERTIES FIXTURES_REQUIRED blender_scene_edited LABELS blender TIMEOUT 300
  PASS_REGULAR_EXPRESSION "scene check passed" FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")

# (d) An OBJ sculpt set (the ICT neutral with vt seams and 12 usemtl groups, two expression
# sculpts) packed by sculptkit; Blender checks key names, positions, UVs and material slots
# against the OBJ files (tests/blender/pack_check.py).
set(SK_ICT_DIR ${CMAKE_SOURCE_DIR}/../shared/data/ict-facekit)
set(SK_PACK_INPUTS ${SK_ICT_DIR}/generic_neutral_mesh.obj ${SK_ICT_DIR}/jawOpen.obj ${SK_ICT_DIR}/eyeBlink_L.obj)
add_test(NAME blender_d_pack
  COMMAND $<TARGET_FILE:sculptkit-cli> pack --rest ${SK_ICT_DIR}/generic_neutral_mesh.obj
          --sculpt ${SK_ICT_DIR}/jawOpen.obj --sculpt ${SK_ICT_DIR}/eyeBlink_L.obj
          -o ${SK_BLENDER_DIR}/packed.glb)
set_tests_properties(blender_d_pack PROPERTIES
  FIXTURES_REQUIRED blender_dir FIXTURES_SETUP blender_packed LABELS blender)
add_test(NAME blender_d_pack_check
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/pack_check.py
          -- ${SK_BLENDER_DIR}/packed.glb ${SK_PACK_INPUTS})
set_tests_properties(blender_d_pack_check PROPERTIES
  FIXTURES_REQUIRED blender_packed LABELS blender TIMEOUT 300
  PASS_REGULAR_EXPRESSION "pack check passed" FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")

# (c) Bandage of the body's Puff with a sphere around the left eye's front: the eye's selected
# vertices are ignored (named on stdout), and the eye mesh gets no Puff target.
add_test(NAME blender_c_scene_bandage_scoped
  COMMAND $<TARGET_FILE:sculptkit-cli> bandage --mesh ${SK_SCENE} -o ${SK_BLENDER_DIR}/scene_scoped.glb
          --sculpt Puff --select sphere:0.62,1.68,0.52,0.3)
set_tests_properties(blender_c_scene_bandage_scoped PROPERTIES
  FIXTURES_REQUIRED blender_scene FIXTURES_SETUP blender_scene_scoped LABELS blender
  PASS_REGULAR_EXPRESSION "ignored [0-9]+ selected vertices on EyeL \\([0-9]+\\) \\(their mesh has no such sculpt")
add_test(NAME blender_c_scene_scoped_info
  COMMAND $<TARGET_FILE:sculptkit-cli> info ${SK_BLENDER_DIR}/scene_scoped.glb)
set_tests_properties(blender_c_scene_scoped_info PROPERTIES
  FIXTURES_REQUIRED blender_scene_scoped LABELS blender
  PASS_REGULAR_EXPRESSION "  Puff  max displacement [0-9.]+  on: BodyMesh\n  Blink  max displacement [0-9.]+  on: EyeMesh\n")
# (e) Blender builds a skinned arm with an elbow-bending action (tests/blender/export_skinned_arm.py);
# sculptkit bandages the collapsed elbow at the action's 135° frame (1 s), once writing the fixed
# posed mesh (OBJ) and once the corrective; `corrective` turns the OBJ into the same corrective.
# Blender imports both outputs, poses them with the key at 1 and compares with the OBJ
# (tests/blender/pose_check.py).
set(SK_POSE_SELECT --pose Bend@1 --select sphere:2,0,0,0.6)
add_test(NAME blender_e_arm_export
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/export_skinned_arm.py -- ${SK_BLENDER_DIR}/arm.glb)
set_tests_properties(blender_e_arm_export PROPERTIES
  FIXTURES_REQUIRED blender_dir FIXTURES_SETUP blender_arm LABELS blender TIMEOUT 300)
add_test(NAME blender_e_bandage_posed
  COMMAND $<TARGET_FILE:sculptkit-cli> bandage --mesh ${SK_BLENDER_DIR}/arm.glb ${SK_POSE_SELECT}
          -o ${SK_BLENDER_DIR}/arm_fixed_posed.obj)
add_test(NAME blender_e_bandage_corrective
  COMMAND $<TARGET_FILE:sculptkit-cli> bandage --mesh ${SK_BLENDER_DIR}/arm.glb ${SK_POSE_SELECT}
          --as elbow_fix -o ${SK_BLENDER_DIR}/arm_bandaged.glb)
set_tests_properties(blender_e_bandage_posed blender_e_bandage_corrective PROPERTIES
  FIXTURES_REQUIRED blender_arm FIXTURES_SETUP blender_arm_fixed LABELS blender)
add_test(NAME blender_e_corrective
  COMMAND $<TARGET_FILE:sculptkit-cli> corrective --mesh ${SK_BLENDER_DIR}/arm.glb --pose Bend@1
          --posed ${SK_BLENDER_DIR}/arm_fixed_posed.obj --as elbow_fix -o ${SK_BLENDER_DIR}/arm_corrective.glb)
set_tests_properties(blender_e_corrective PROPERTIES
  FIXTURES_REQUIRED blender_arm_fixed FIXTURES_SETUP blender_arm_corrective LABELS blender
  PASS_REGULAR_EXPRESSION "0 near-singular")
foreach(out arm_bandaged arm_corrective)
  add_test(NAME blender_e_pose_check_${out}
    COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/pose_check.py
            -- ${SK_BLENDER_DIR}/arm.glb ${SK_BLENDER_DIR}/${out}.glb ${SK_BLENDER_DIR}/arm_fixed_posed.obj elbow_fix)
  set_tests_properties(blender_e_pose_check_${out} PROPERTIES
    FIXTURES_REQUIRED "blender_arm_fixed;blender_arm_corrective" LABELS blender TIMEOUT 300
    PASS_REGULAR_EXPRESSION "pose check ok" FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
endforeach()
# (e) Lossless write-back (issue 22): sculptkit writes back the AnimatedMorphCube, a skinned file
# and Blender's character scene with targets added and edited; Blender imports each output and
# finds the input's shape keys in their order, vertex groups, UV layers and actions.
set(SK_ASSIMP_GLTF /usr/share/assimp/models/glTF2)
add_test(NAME blender_e_writeback_write
  COMMAND test_gltf_write_back --gtest_filter=Blender.WriteBackFilesForImport)
set_tests_properties(blender_e_writeback_write PROPERTIES
  FIXTURES_REQUIRED "blender_dir;blender_scene" FIXTURES_SETUP blender_writeback LABELS blender
  ENVIRONMENT "SK_BLENDER_OUT=${SK_BLENDER_DIR};SK_BLENDER_SCENE=${SK_SCENE}"
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")
add_test(NAME blender_e_writeback_check
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/writeback_check.py --
          ${SK_ASSIMP_GLTF}/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf
          ${SK_BLENDER_DIR}/writeback_cube.glb
          ${SK_ASSIMP_GLTF}/simple_skin/simple_skin.gltf ${SK_BLENDER_DIR}/writeback_skin.glb
          ${SK_SCENE} ${SK_BLENDER_DIR}/writeback_scene.glb)
set_tests_properties(blender_e_writeback_check PROPERTIES
  FIXTURES_REQUIRED blender_writeback LABELS blender TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback|Error:")

# (f) A skinned character made by Blender (armature, vertex groups, shape keys, a bone-rotation
# action and a shape-key action): sculptkit's write-back after an edit, compared as JSON with
# accessor data as numbers, changes only the edited targets; validator clean.
add_test(NAME blender_f_rigged_export
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/export_rigged.py -- ${SK_BLENDER_DIR}/rigged.glb)
set_tests_properties(blender_f_rigged_export PROPERTIES
  FIXTURES_REQUIRED blender_dir FIXTURES_SETUP blender_rigged LABELS blender TIMEOUT 300)
add_test(NAME blender_f_rigged_writeback
  COMMAND test_gltf_write_back --gtest_filter=Blender.RiggedCharacterWriteBackChangesOnlyTheEdit)
set_tests_properties(blender_f_rigged_writeback PROPERTIES
  FIXTURES_REQUIRED blender_rigged LABELS blender
  ENVIRONMENT SK_BLENDER_RIGGED=${SK_BLENDER_DIR}/rigged.glb
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")
