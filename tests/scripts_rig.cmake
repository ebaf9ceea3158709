# Rig and correctives, label "rig": the corrective inversion against numpy's own linear blend
# skinning (tests/rig/corrective_numpy_check.py), run by the system Python that has numpy.
find_program(SK_PYTHON3_NUMPY NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SK_PYTHON3_NUMPY)
  message(STATUS "/usr/bin/python3 not found: the corrective numpy check is not registered")
  return()
endif()
add_test(NAME rig_corrective_numpy
  COMMAND ${SK_PYTHON3_NUMPY} ${CMAKE_CURRENT_SOURCE_DIR}/rig/corrective_numpy_check.py
          $<TARGET_FILE:sculptkit-cli> ${CMAKE_BINARY_DIR}/rig-numpy)
set_tests_properties(rig_corrective_numpy PROPERTIES LABELS rig TIMEOUT 300
  PASS_REGULAR_EXPRESSION "corrective numpy check ok" FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
