# The Python module `import pmvs` (docs/python.md): pybind11 over pmvs_sim, built into
# build/python/pmvs.cpython-*.so (PYTHONPATH=build/python) and installed by cmake --install into
# Debian's python3 site folder, <prefix>/lib/python3/dist-packages (component "python", not in
# the .deb packages).
set(PMVS_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where cmake --install puts the Python module, relative to the prefix")
file(GLOB _py_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# NO_EXTRAS: no LTO (the libraries are not built for it); hidden visibility is set below.
pybind11_add_module(pmvs_python MODULE NO_EXTRAS ${_py_src})
set_target_properties(pmvs_python PROPERTIES OUTPUT_NAME pmvs
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(pmvs_python PRIVATE pmvs_sim)
# From the installed module's folder to the prefix (to find bin/pmvs and share/pmvs): relative,
# so the module holds no path of the build machine and a moved prefix keeps working.
file(RELATIVE_PATH _to_prefix /${PMVS_PYTHON_INSTALL_DIR} /)
target_compile_definitions(pmvs_python PRIVATE PMVS_PYTHON_TO_PREFIX="${_to_prefix}")
# The module runs `pmvs run` workers for campaigns (py_campaign.cc): build the binary with it.
add_dependencies(pmvs_python pmvs)
install(TARGETS pmvs_python LIBRARY DESTINATION ${PMVS_PYTHON_INSTALL_DIR} COMPONENT python)
# pmvs.gym (python/py_gym.cc) runs python/servo_env.py, compiled in as a raw string so that the
# module stays one file: servo_env_source.inc is rewritten when the .py file changes.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/servo_env.py _env_src)
set(_env_inc ${CMAKE_CURRENT_BINARY_DIR}/servo_env_source.inc)
set(_env_new "R\"pmvs_py(${_env_src})pmvs_py\"\n")
set(_env_old "")
if(EXISTS ${_env_inc})
  file(READ ${_env_inc} _env_old)
endif()
if(NOT _env_old STREQUAL _env_new)
  file(WRITE ${_env_inc} "${_env_new}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/servo_env.py)
target_include_directories(pmvs_python PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
