# GUI tests: the real window under Xvfb with Mesa's software OpenGL, driven by xdotool. Each has
# its own display, but they run one at a time: their waits are timed for one software-rendered
# window on a 2-core machine.
if(SK_BUILD_GUI)
  find_program(SK_XVFB Xvfb)
  find_program(SK_XDOTOOL xdotool)
  find_program(SK_IMPORT import)
  if(SK_XVFB AND SK_XDOTOOL AND SK_IMPORT)
    add_test(NAME gui_screenshot_sample
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/screenshot_sample.sh $<TARGET_FILE:sculptkit>
                     ${CMAKE_CURRENT_BINARY_DIR}/gui_screenshot_sample)
    set_tests_properties(gui_screenshot_sample PROPERTIES LABELS gui TIMEOUT 180
                         RESOURCE_LOCK gui_window)
    add_test(NAME gui_paint_bandage_export
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/paint_bandage_export.sh
                     $<TARGET_FILE:sculptkit> $<TARGET_FILE:sculptkit-cli>
                     ${CMAKE_CURRENT_BINARY_DIR}/gui_paint_bandage_export)
    set_tests_properties(gui_paint_bandage_export PROPERTIES LABELS gui TIMEOUT 300
                         FIXTURES_SETUP gui_export RESOURCE_LOCK gui_window)
    if(SK_BLENDER)
      # Blender imports the app's export: shape-key names and displacements.
      add_test(NAME gui_blender_check
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_check.sh ${SK_BLENDER}
                       $<TARGET_FILE:sculptkit-cli> ${CMAKE_CURRENT_BINARY_DIR}/gui_paint_bandage_export/export.glb)
      set_tests_properties(gui_blender_check PROPERTIES LABELS gui TIMEOUT 300
                           FIXTURES_REQUIRED gui_export FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
      # A Blender-made character scene: framed box = Blender's world box, strokes at the parts'
      # Blender positions paint those parts.
      add_test(NAME gui_blender_scene
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_scene.sh $<TARGET_FILE:sculptkit>
                       ${SK_BLENDER} ${CMAKE_CURRENT_BINARY_DIR}/gui_blender_scene)
      set_tests_properties(gui_blender_scene PROPERTIES LABELS gui TIMEOUT 180
                           RESOURCE_LOCK gui_window PASS_REGULAR_EXPRESSION "blender_scene: ok")
      # The Parts commands on that character: lock the eyes, hide the hat, isolate the body,
      # show all and hide the hat again, paint across the visible locked eyes, Bandage, export;
      # Blender finds the eyes and the hat unchanged.
      add_test(NAME gui_parts_panel
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/parts_panel.sh $<TARGET_FILE:sculptkit>
                       ${SK_BLENDER} ${CMAKE_CURRENT_BINARY_DIR}/gui_parts_panel)
      set_tests_properties(gui_parts_panel PROPERTIES LABELS gui TIMEOUT 240
                           RESOURCE_LOCK gui_window PASS_REGULAR_EXPRESSION "parts_panel: ok")
      # The "Split instances?" modal on that character: the eyes (one mesh) bandaged differently,
      # Save asks, Cancel writes nothing, Export asks again, Split instances writes EyeR's own mesh.
      find_program(SK_PYTHON3 python3 REQUIRED)
      add_test(NAME gui_split_instances
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/split_instances.sh $<TARGET_FILE:sculptkit>
                       ${SK_BLENDER} ${SK_PYTHON3} ${CMAKE_CURRENT_BINARY_DIR}/gui_split_instances)
      set_tests_properties(gui_split_instances PROPERTIES LABELS gui TIMEOUT 240
                           RESOURCE_LOCK gui_window PASS_REGULAR_EXPRESSION "split_instances: ok")
    endif()
    # A USD character: open, bandage live, export (needs usd-core for the Python below).
    if(SK_USD_PYTHON)
      add_test(NAME gui_usd_bandage_export
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/usd_bandage_export.sh $<TARGET_FILE:sculptkit>
                       $<TARGET_FILE:sculptkit-cli> ${CMAKE_SOURCE_DIR}/assets/sample_arm.glb ${SK_USD_PYTHON}
                       ${CMAKE_CURRENT_BINARY_DIR}/gui_usd_bandage_export)
      set_tests_properties(gui_usd_bandage_export PROPERTIES LABELS gui TIMEOUT 300
                           RESOURCE_LOCK gui_window)
    endif()
    add_test(NAME gui_kill_restore
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/kill_restore.sh
                     $<TARGET_FILE:sculptkit> $<TARGET_FILE:sculptkit-cli>
                     ${CMAKE_SOURCE_DIR}/assets/sample_arm.glb ${CMAKE_CURRENT_BINARY_DIR}/gui_kill_restore)
    set_tests_properties(gui_kill_restore PROPERTIES LABELS gui TIMEOUT 300
                         RESOURCE_LOCK gui_window)
    add_test(NAME gui_transfer_dialog
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/transfer_dialog.sh
                     $<TARGET_FILE:sculptkit> $<TARGET_FILE:sculptkit-cli>
                     ${CMAKE_SOURCE_DIR}/assets/sample_arm.glb ${CMAKE_SOURCE_DIR}/assets/sample_arm_target.glb
                     ${CMAKE_CURRENT_BINARY_DIR}/gui_transfer_dialog)
    set_tests_properties(gui_transfer_dialog PROPERTIES LABELS gui TIMEOUT 300
                         RESOURCE_LOCK gui_window)
    # Seeded random clicks, drags, keys and menu use; then a clean quit and an autosave that restores.
    add_test(NAME gui_monkey
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/monkey.sh
                     $<TARGET_FILE:sculptkit> $<TARGET_FILE:sculptkit-cli> ${CMAKE_CURRENT_BINARY_DIR}/gui_monkey)
    set_tests_properties(gui_monkey PROPERTIES LABELS gui TIMEOUT 400
                         RESOURCE_LOCK gui_window)
    # Flip and split on the ICT face in the app give the CLI's sculpts bit for bit.
    set(SK_ICT_DIR ${CMAKE_SOURCE_DIR}/../shared/data/ict-facekit)
    add_test(NAME gui_symmetry_flip_split
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/symmetry_flip_split.sh
                     $<TARGET_FILE:sculptkit> $<TARGET_FILE:sculptkit-cli> ${SK_ICT_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/gui_symmetry_flip_split)
    set_tests_properties(gui_symmetry_flip_split PROPERTIES LABELS gui TIMEOUT 180
                         RESOURCE_LOCK gui_window)
    # Bandage live on the ICT face at 106k vertices: first preview and dab times from the app's log.
    add_executable(sk_subdivided_face ${CMAKE_CURRENT_SOURCE_DIR}/gui/subdivided_face.cpp)
    target_link_libraries(sk_subdivided_face PRIVATE sculptkit_core sk_baselines)
    add_test(NAME gui_live_106k
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/live_106k.sh
                     $<TARGET_FILE:sculptkit> $<TARGET_FILE:sk_subdivided_face>
                     ${SK_ICT_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui_live_106k)
    set_tests_properties(gui_live_106k PROPERTIES LABELS gui TIMEOUT 300
                         RESOURCE_LOCK gui_window)
    if(SK_BLENDER AND SK_BUILD_PYTHON AND NOT SK_SANITIZE)
      # Pose window: Blender's skinned arm bent to 135°, the elbow bandaged live in pose, Apply as a
      # corrective, exported; Blender evaluates the export at that frame with the key at 1.
      add_test(NAME gui_pose_corrective
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/pose_corrective.sh $<TARGET_FILE:sculptkit>
                       $<TARGET_FILE:sculptkit-cli> ${SK_BLENDER} ${Python_EXECUTABLE} ${SK_PYTHON_DIR}
                       ${CMAKE_CURRENT_BINARY_DIR}/gui_pose_corrective)
      set_tests_properties(gui_pose_corrective PROPERTIES LABELS gui TIMEOUT 300 RESOURCE_LOCK gui_window
                           PASS_REGULAR_EXPRESSION "pose_corrective: ok")
    endif()
  else()
    message(STATUS "GUI tests disabled: need Xvfb, xdotool and ImageMagick")
  endif()
endif()
