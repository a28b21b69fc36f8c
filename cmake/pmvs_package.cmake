# cpack -G DEB in the build folder: three Debian packages from the install rules
# (cmake/pmvs_install.cmake):
#   pmvs      bin/pmvs and share/pmvs; Depends from dpkg-shlibdeps on the binary (MuJoCo, OSMesa,
#             libpng, libjpeg, yaml-cpp, ...), plus libegl1, which pmvs opens with dlopen (--gl egl) and so
#             is invisible to dpkg-shlibdeps; the report's Python packages and ffmpeg are Recommends.
#   pmvs-dev  headers, static libraries, the CMake package; Depends on the -dev packages that
#             find_package(pmvs) looks for.
#   python3-pmvs  the Python module in /usr/lib/python3/dist-packages, Debian's python3 path
#             (python/CMakeLists.txt); Depends from dpkg-shlibdeps on the module, plus pmvs (its
#             share folder and the campaign workers' executable), python3-numpy and the Python
#             minor version the module's ABI tag names (pmvs.cpython-3XY-*.so).
# README.md ("Install and package") says how the package was checked on Debian 12.
set(CPACK_PACKAGE_NAME pmvs)
set(CPACK_PACKAGE_VENDOR "pmvs")
set(CPACK_PACKAGE_CONTACT "pmvs maintainers <pmvs@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "photometric-moment visual servoing on a simulated robot")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
if(TARGET pmvs_python)
  list(APPEND CPACK_COMPONENTS_ALL python)  # python3-pmvs, below
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME pmvs)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libegl1")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3, python3-matplotlib, python3-numpy, ffmpeg")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
  "The pmvs command: servo runs, campaigns, moments of an image, reports.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME pmvs-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "pmvs (= ${PROJECT_VERSION}), libeigen3-dev, libmujoco-dev, libqhull-dev, libosmesa6-dev, libpng-dev, libjpeg-dev, libyaml-cpp-dev, nlohmann-json3-dev, pkg-config")
set(CPACK_COMPONENT_DEV_DESCRIPTION
  "pmvs's libraries for other CMake projects: find_package(pmvs) gives pmvs::math and pmvs::sim.")
if(TARGET pmvs_python)
  # The module's ABI tag is this minor version's: python3 (>= 3.11), python3 (<< 3.12) on Debian 12.
  math(EXPR _py_next "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-pmvs)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "pmvs (= ${PROJECT_VERSION}), python3-numpy, \
python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), \
python3 (<< ${Python3_VERSION_MAJOR}.${_py_next})")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION
    "import pmvs: moments, features, renders, runs, campaigns and servo laws written in Python.")
endif()
include(CPack)
