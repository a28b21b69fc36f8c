# Install rules, the CMake package (find_package(pmvs) -> pmvs::math, pmvs::sim) and the build
# tree's share-folder marker. Layout under the prefix:
#   bin/pmvs
#   include/pmvs/<layer>/*.h          (#include <pmvs/moments/moments.h>, or "moments/moments.h")
#   lib/libpmvs_math.a, lib/libpmvs_sim.a
#   lib/cmake/pmvs/                   pmvsConfig.cmake, pmvsConfigVersion.cmake, targets
#   share/pmvs/{models,scenarios,textures,scripts}
# The binary finds share/pmvs from its own path (src/io/share_dir.h), so a prefix can be moved.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# A build-tree executable finds the shipped files in the source tree through this marker, written
# next to each build-tree executable (the app, the tests, the benchmarks) and the Python module. It is never installed,
# so an installed pmvs cannot reach the source tree; the path is data, not compiled in, so the
# libraries hold no path of the machine that built them.
foreach(_dir "" tests bench python)
  file(WRITE ${PROJECT_BINARY_DIR}/${_dir}/pmvs-share-dir "${PROJECT_SOURCE_DIR}\n")
endforeach()

set_target_properties(pmvs_math PROPERTIES EXPORT_NAME math)
set_target_properties(pmvs_sim PROPERTIES EXPORT_NAME sim)
set(PMVS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pmvs)

install(TARGETS pmvs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS pmvs_math EXPORT pmvsMathTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(TARGETS pmvs_sim EXPORT pmvsSimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
# The headers of the libraries (src/app is the command line, not a library).
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pmvs COMPONENT dev
  FILES_MATCHING PATTERN "*.h" PATTERN "*.inc"
  PATTERN "app" EXCLUDE)
install(DIRECTORY models scenarios textures DESTINATION ${CMAKE_INSTALL_DATADIR}/pmvs
  COMPONENT runtime)
# pmvs run --report, pmvs report and the campaign plots call these (src/io/share_dir.h).
install(FILES scripts/report.py scripts/campaign_plot.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pmvs/scripts COMPONENT runtime)
install(DIRECTORY scripts/pmvs_report DESTINATION ${CMAKE_INSTALL_DATADIR}/pmvs/scripts
  COMPONENT runtime FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

install(EXPORT pmvsMathTargets NAMESPACE pmvs:: DESTINATION ${PMVS_CMAKE_DIR} COMPONENT dev)
install(EXPORT pmvsSimTargets NAMESPACE pmvs:: DESTINATION ${PMVS_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(cmake/pmvsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pmvsConfig.cmake INSTALL_DESTINATION ${PMVS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pmvsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pmvsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/pmvsConfigVersion.cmake
  DESTINATION ${PMVS_CMAKE_DIR} COMPONENT dev)
