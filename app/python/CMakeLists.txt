# The Python package `sculptkit` for the system Python, the one Debian's Blender 3.4 embeds, so one
# build serves scripts and the Blender add-on. The pybind11 extension `sculptkit._core` is built
# into build/python/sculptkit/ beside the package's pure-Python files (app/python/sculptkit/:
# __init__.py re-exporting the extension, its stub __init__.pyi, submodules). Installed (component
# "python") into <prefix>/lib/python3.X/dist-packages, which Debian's python3 searches for prefix
# /usr/local.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Not the first python3 on PATH (often a pyenv one): Blender embeds the system interpreter.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the sculptkit module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Off by default under sanitizers: an instrumented extension cannot load into python3.
if(pybind11_FOUND AND NOT SK_SANITIZE)
  set(SK_PYTHON_DEFAULT ON)
else()
  set(SK_PYTHON_DEFAULT OFF)
endif()
option(SK_BUILD_PYTHON "Build the Python module and the Blender add-on" ${SK_PYTHON_DEFAULT})
if(NOT SK_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "SK_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-dev)")
endif()

# The module is a shared object, so the static libraries it links must be position independent.
set_property(TARGET sculptkit_core sculptkit_common PROPERTY POSITION_INDEPENDENT_CODE ON)

set(SK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "The folder to put on PYTHONPATH")
set(SK_PYTHON_PACKAGE_DIR ${SK_PYTHON_DIR}/sculptkit CACHE INTERNAL "Where the package is built")
file(GLOB SK_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(sculptkit_python ${SK_PYTHON_SOURCES})
set_target_properties(sculptkit_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SK_PYTHON_PACKAGE_DIR})
target_link_libraries(sculptkit_python PRIVATE sculptkit_core sculptkit_common)

file(GLOB SK_PYTHON_PACKAGE_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sculptkit/*.py ${CMAKE_CURRENT_SOURCE_DIR}/sculptkit/py.typed)
set(SK_PYTHON_PACKAGE_COPIES "")
foreach(file ${SK_PYTHON_PACKAGE_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${SK_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${SK_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${file})
  list(APPEND SK_PYTHON_PACKAGE_COPIES ${SK_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(sculptkit_python_package ALL DEPENDS ${SK_PYTHON_PACKAGE_COPIES})
add_dependencies(sculptkit_python sculptkit_python_package)

# The stub gets the tool keywords' defaults from the built module's settings tables
# (stub_defaults.py), so they are written once, in core. -P: the source package beside the script
# must not shadow the built one.
set(SK_PYTHON_STUB ${SK_PYTHON_PACKAGE_DIR}/__init__.pyi)
add_custom_command(OUTPUT ${SK_PYTHON_STUB}
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SK_PYTHON_DIR} ${Python_EXECUTABLE} -B -P
          ${CMAKE_CURRENT_SOURCE_DIR}/stub_defaults.py ${CMAKE_CURRENT_SOURCE_DIR}/sculptkit/__init__.pyi
          ${SK_PYTHON_STUB}
  DEPENDS sculptkit_python ${CMAKE_CURRENT_SOURCE_DIR}/stub_defaults.py
          ${CMAKE_CURRENT_SOURCE_DIR}/sculptkit/__init__.pyi
  COMMENT "Writing the sculptkit stub with the settings tables' defaults")
add_custom_target(sculptkit_python_stub ALL DEPENDS ${SK_PYTHON_STUB})
list(APPEND SK_PYTHON_PACKAGE_COPIES ${SK_PYTHON_STUB})
set(SK_PYTHON_PACKAGE_COPIES ${SK_PYTHON_PACKAGE_COPIES} CACHE INTERNAL "The package's built files")

set(SK_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Install folder of the sculptkit module, relative to the prefix")
install(TARGETS sculptkit_python LIBRARY DESTINATION ${SK_PYTHON_INSTALL_DIR}/sculptkit
        COMPONENT python)
install(FILES ${SK_PYTHON_PACKAGE_FILES} ${SK_PYTHON_STUB} DESTINATION ${SK_PYTHON_INSTALL_DIR}/sculptkit
        COMPONENT python)
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/sculptkit-farm DESTINATION bin COMPONENT python)
