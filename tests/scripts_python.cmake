# The Python module and the Blender add-on, label "python": pytest on the module (each test file
# one ctest, run by the system Python the module is built for), an installed copy, and headless
# Blender driving the add-on installed from its zip.
if(NOT SK_BUILD_PYTHON)
  message(STATUS "SK_BUILD_PYTHON is off: the Python module tests are not registered")
  return()
endif()
if(SK_SANITIZE)
  # An ASan-instrumented extension cannot be loaded into an uninstrumented interpreter.
  message(STATUS "SK_SANITIZE: the Python module tests are not registered")
  return()
endif()

set(SK_PYTHON_ENV
  PYTHONPATH=${SK_PYTHON_DIR}
  SK_CLI=$<TARGET_FILE:sculptkit-cli>
  SK_SOURCE_DIR=${CMAKE_SOURCE_DIR}
  PYTHONDONTWRITEBYTECODE=1)
file(GLOB SK_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(file ${SK_PYTEST_FILES})
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" name ${name})
  add_test(NAME ${name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "${SK_PYTHON_ENV}")
endforeach()
# It measures how long a watcher thread waits while two solver threads run (the GIL released):
# another test sharing the cores would stretch those waits, so it runs alone.
set_tests_properties(python_threads PROPERTIES RUN_SERIAL TRUE)

# Document.parts on the character Blender exports (the blender_scene fixture of scripts_blender.cmake).
if(TEST blender_c_scene_export)
  add_test(NAME python_scene_parts
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/scene_parts_check.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_scene_parts PROPERTIES LABELS "python;blender" TIMEOUT 600
    FIXTURES_REQUIRED blender_scene ENVIRONMENT "${SK_PYTHON_ENV};SK_SCENE=${SK_SCENE}")
endif()

# `cmake --install` of the python component into a scratch prefix, imported from there alone.
set(SK_PYTHON_PREFIX ${CMAKE_BINARY_DIR}/python-install)
add_test(NAME python_install
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --component python --prefix ${SK_PYTHON_PREFIX})
set_tests_properties(python_install PROPERTIES LABELS python FIXTURES_SETUP python_installed)
add_test(NAME python_installed_import
  COMMAND ${Python_EXECUTABLE} -c
    "import sculptkit, sys; p = sculptkit.__file__; print(p); sys.exit(0 if p.startswith(sys.argv[1]) and sculptkit.quad_sphere(2)[0].num_vertices == 26 else 1)"
    ${SK_PYTHON_PREFIX}/${SK_PYTHON_INSTALL_DIR})
set_tests_properties(python_installed_import PROPERTIES LABELS python
  FIXTURES_REQUIRED python_installed
  ENVIRONMENT PYTHONPATH=${SK_PYTHON_PREFIX}/${SK_PYTHON_INSTALL_DIR})
# The installed sculptkit-farm script runs from the installed package alone.
add_test(NAME python_installed_farm
  COMMAND ${SK_PYTHON_PREFIX}/bin/sculptkit-farm transfer --help)
set_tests_properties(python_installed_farm PROPERTIES LABELS python
  FIXTURES_REQUIRED python_installed PASS_REGULAR_EXPRESSION "--scheduler"
  ENVIRONMENT PYTHONPATH=${SK_PYTHON_PREFIX}/${SK_PYTHON_INSTALL_DIR})

if(NOT SK_BLENDER)
  message(STATUS "blender not found: the Blender add-on test is not registered")
  return()
endif()
# Blender installs add-ons into its user scripts folder: a scratch one, not the user's.
set(SK_ADDON_TEST_DIR ${CMAKE_BINARY_DIR}/blender-addon)
add_test(NAME blender_addon
  COMMAND ${CMAKE_COMMAND} -E env BLENDER_USER_SCRIPTS=${SK_ADDON_TEST_DIR}/scripts
          ${SK_BLENDER_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_addon_check.py --
          ${CMAKE_BINARY_DIR}/blender/sculptkit_blender.zip ${CMAKE_SOURCE_DIR}/assets
          $<TARGET_FILE:sculptkit-cli> ${SK_ADDON_TEST_DIR}/work)
set_tests_properties(blender_addon PROPERTIES LABELS "python;blender" TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
