# Transfer → Blender: the ICT expressions transferred onto a rotated new identity by
# `sculptkit-cli transfer` (glTF route) import into Blender with every shape-key name.
if(NOT SK_BLENDER)
  message(STATUS "blender not found: the transfer import test is not registered")
  return()
endif()

set(SK_TRANSFER_BLENDER_DIR ${CMAKE_BINARY_DIR}/blender-transfer)

add_test(NAME blender_transfer_prepare
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SK_TRANSFER_BLENDER_DIR})
set_tests_properties(blender_transfer_prepare PROPERTIES FIXTURES_SETUP transfer_dir LABELS blender)

add_test(NAME blender_transfer_write
  COMMAND test_cli_transfer --gtest_filter=CliTransfer.GltfRouteKeepsNamesAndStaticParts)
set_tests_properties(blender_transfer_write PROPERTIES
  FIXTURES_REQUIRED transfer_dir FIXTURES_SETUP transfer_written LABELS blender
  ENVIRONMENT SK_TRANSFER_BLENDER_OUT=${SK_TRANSFER_BLENDER_DIR}
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")

add_test(NAME blender_transfer_import
  COMMAND ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/transfer_import_check.py
          -- ${SK_TRANSFER_BLENDER_DIR}/transfer.glb jawOpen eyeBlink_L)
set_tests_properties(blender_transfer_import PROPERTIES
  FIXTURES_REQUIRED transfer_written LABELS blender TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
