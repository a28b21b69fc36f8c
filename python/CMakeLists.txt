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
