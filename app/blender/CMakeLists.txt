# build/blender/sculptkit_blender.zip: the add-on package with the sculptkit package inside it,
# installable with Blender's Preferences > Add-ons > Install (Blender 3.4 runs the system Python
# the module is built for).
if(NOT SK_BUILD_PYTHON)
  return()
endif()
set(SK_ADDON_STAGE ${CMAKE_BINARY_DIR}/blender/stage)
set(SK_ADDON_ZIP ${CMAKE_BINARY_DIR}/blender/sculptkit_blender.zip)
file(GLOB SK_ADDON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sculptkit_blender/*.py)
add_custom_command(OUTPUT ${SK_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SK_ADDON_STAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SK_ADDON_STAGE}/sculptkit_blender
  COMMAND ${CMAKE_COMMAND} -E copy ${SK_ADDON_SOURCES} ${SK_ADDON_STAGE}/sculptkit_blender/
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${SK_PYTHON_PACKAGE_DIR}
          ${SK_ADDON_STAGE}/sculptkit_blender/sculptkit
  COMMAND ${CMAKE_COMMAND} -E rm -f ${SK_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${SK_ADDON_STAGE}
          ${CMAKE_COMMAND} -E tar cf ${SK_ADDON_ZIP} --format=zip sculptkit_blender
  DEPENDS ${SK_ADDON_SOURCES} sculptkit_python ${SK_PYTHON_PACKAGE_COPIES}
  COMMENT "Packing the Blender add-on sculptkit_blender.zip")
add_custom_target(blender_addon ALL DEPENDS ${SK_ADDON_ZIP})
add_dependencies(blender_addon sculptkit_python_stub)
