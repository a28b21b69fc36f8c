find_package(GTest REQUIRED)
# OpenCV is a reference here only (pmvs itself reads and writes images with libpng and libjpeg):
# linked into the tests that compare against it, below.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(VISP QUIET)
include(GoogleTest)

# tests/math/*_test.cc: the math core alone (pmvs_math: no MuJoCo, no GL), labels "unit;math".
# tests/unit/*_test.cc: simulator, scenarios, io, CLI without rendering, label "unit".
# tests/gl/*_test.cc: need an off-screen GL context (MuJoCo rendering), label "gl".
# tests/viSP/*_test.cc: compare against ViSP 3.5, label "unit;visp".
# The tests of hostile inputs, output folders, signals and the environment (docs/reliability.md)
# also get label "reliability", and each runs under tests/support/stray_writes.sh: in a mount
# namespace of its own with /tmp and HOME empty, failing if it leaves anything there outside its
# TMPDIR (docs/reliability.md, "The suite's own writes").
set(PMVS_RELIABILITY_TESTS bad_inputs_test planted_links_test output_safety_test closed_pipe_test
  interrupt_test output_safety_run_test texture_path_test hostile_environment_test)
function(pmvs_add_tests dir labels libs needs_cli)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${_tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cc)
    set(_test_labels "${labels}")
    if(name IN_LIST PMVS_RELIABILITY_TESTS)
      string(APPEND _test_labels ";reliability")
      # gtest_discover_tests runs the test, and lists it, through the emulator.
      set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR
        "${CMAKE_CURRENT_SOURCE_DIR}/support/stray_writes.sh;${PROJECT_SOURCE_DIR}")
    endif()
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
    # The heavy computing is in the libraries (-O3); tests compile faster at -O1 (CI on 2 cores).
    target_compile_options(${name} PRIVATE -O1)
    target_compile_definitions(${name} PRIVATE PMVS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PMVS_BINARY="$<TARGET_FILE:pmvs>")
    if(needs_cli)
      add_dependencies(${name} pmvs)
    endif()
    gtest_discover_tests(${name} TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60)
    # gtest_discover_tests keeps only the first label of a list: set them all after discovery.
    # A GTEST_SKIP (e.g. a case that needs root to mount a tmpfs) is reported by ctest as
    # skipped, not passed.
    set(_labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${_labels_file}
      "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${_test_labels}\"\n    SKIP_REGULAR_EXPRESSION \"\\\\[  SKIPPED \\\\]\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels_file})
  endforeach()
endfunction()

pmvs_add_tests(math "unit;math" "pmvs_math" OFF)
pmvs_add_tests(unit "unit" "pmvs_sim" ON)
pmvs_add_tests(gl "gl" "pmvs_sim" ON)
# report_test (pmvs report + headless Chromium) also gets label "report". gtest_discover_tests
# drops all but the first label of a list, so set them from a ctest include run after discovery.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/report_labels.cmake
  "if(EXISTS \"${CMAKE_CURRENT_BINARY_DIR}/report_test[1]_tests.cmake\")\n"
  "  set_tests_properties(ReportCommand.MissingRunDirOrSummaryIsAUsageError\n"
  "    ReportCommand.ShortRunReportLoadsInChromium PROPERTIES LABELS \"gl;report\")\n"
  "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  ${CMAKE_CURRENT_BINARY_DIR}/report_labels.cmake)
pmvs_add_tests(robustness "robustness;gl" "pmvs_sim" ON)
foreach(_t projection_test render_scene_test texture_path_test moments_simd_test image_decode_test
    image_decode_jpeg_netpbm_test)
  target_link_libraries(${_t} PRIVATE ${OpenCV_LIBS})
endforeach()
if(VISP_FOUND)
  file(GLOB _visp_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/visp/*_test.cc)
  pmvs_add_tests(visp "unit;visp" "pmvs_math;${VISP_LIBRARIES}" OFF)
  foreach(src ${_visp_tests})
    get_filename_component(name ${src} NAME_WE)
    target_include_directories(${name} PRIVATE ${VISP_INCLUDE_DIRS})
  endforeach()
  # ViSP's own closed loop (tests/reference/visp_closed_loop.*) against pmvs's free camera from
  # the same poses: labels visp and gl (pmvs renders with MuJoCo). visp_reference is the same
  # loop as a command, for comparisons over many poses (scripts/visp-reference).
  add_library(visp_reference STATIC ${CMAKE_CURRENT_SOURCE_DIR}/reference/visp_closed_loop.cc)
  target_include_directories(visp_reference PUBLIC ${VISP_INCLUDE_DIRS}
    ${CMAKE_CURRENT_SOURCE_DIR}/reference)
  target_link_libraries(visp_reference PUBLIC pmvs_math ${VISP_LIBRARIES})
  add_executable(visp_reference_cli ${CMAKE_CURRENT_SOURCE_DIR}/reference/visp_reference_main.cc)
  set_target_properties(visp_reference_cli PROPERTIES OUTPUT_NAME visp_reference
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(visp_reference_cli PRIVATE visp_reference)
  target_compile_definitions(visp_reference_cli PRIVATE
    PMVS_TEXTURE_DIR="${PROJECT_SOURCE_DIR}/textures")
  pmvs_add_tests(reference "visp;gl" "pmvs_sim;visp_reference" ON)
else()
  message(WARNING "ViSP not found: the ViSP reference tests are not built")
endif()

# The check that the reliability tests run under can fail (tests/support/stray_writes.sh).
add_test(NAME reliability.stray_write_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/stray_writes_test.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/support/stray_writes.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(reliability.stray_write_check PROPERTIES LABELS "unit;reliability"
  SKIP_RETURN_CODE 77)

# The AVX kernel objects export their kernel tables only (src/moments/moment_kernels.h).
add_test(NAME moments.kernel_symbols
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unit/kernel_symbols_test.sh $<TARGET_FILE:pmvs_math>)
set_tests_properties(moments.kernel_symbols PROPERTIES LABELS "unit;math" SKIP_RETURN_CODE 77)

# No file of src/loop reaches a MuJoCo header, directly or through another header
# (docs/architecture.md, "The layers"): scripts/check-mujoco-free preprocesses each with the flags
# of compile_commands.json. The second test holds the check to a plant header that does reach one.
add_test(NAME loop_includes_no_mujoco
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-mujoco-free ${PROJECT_BINARY_DIR})
add_test(NAME loop_mujoco_check_finds_mujoco
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-mujoco-free ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR}/src/plant/mujoco_plant.h)
set_tests_properties(loop_mujoco_check_finds_mujoco PROPERTIES
  PASS_REGULAR_EXPRESSION "src/plant/mujoco_plant.h: reaches [^ ]*mujoco/mujoco.h through")
set_tests_properties(loop_includes_no_mujoco loop_mujoco_check_finds_mujoco PROPERTIES LABELS "unit")

# tests/python: pytest tests of the report code (scripts/pmvs_report, scripts/campaign_plot.py)
# with Debian's python3-pytest; and docs/results.md and docs/3d_scenes.md, regenerated from the
# committed results files by scripts/results, must equal the committed ones. Labels "unit;python".
add_test(NAME python_report_code
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
add_test(NAME results_md_is_current COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/results --check)
# Every committed results file records the behaviour fingerprint of the code that made it
# (scripts/provenance, docs/results.md "Results that cannot go stale"): a change of behaviour makes
# this fail until the results are regenerated (or shown unaltered and their provenance rewritten).
add_test(NAME results_provenance_is_current
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/provenance check --pmvs $<TARGET_FILE:pmvs>)
# The checker itself (tests/provenance/): a planted stale provenance and a results.csv without one
# fail it, a current one passes.
add_test(NAME provenance_checker_finds_stale_results
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/provenance/provenance_check_test.sh ${PROJECT_SOURCE_DIR}
    $<TARGET_FILE:pmvs>)
set_tests_properties(python_report_code results_md_is_current results_provenance_is_current
  provenance_checker_finds_stale_results PROPERTIES LABELS "unit;python"
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;PMVS=$<TARGET_FILE:pmvs>")

# tests/pymodule: pytest tests of the Python module (`import pmvs`, docs/python.md) against the
# command line. Labels "python;gl" (they render).
if(TARGET pmvs_python)
  add_test(NAME python_module
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/pymodule)
  set_tests_properties(python_module PROPERTIES LABELS "python;gl" TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PMVS_BINARY=$<TARGET_FILE:pmvs>;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endif()

# tests/install/: cmake --install into a temporary prefix, then use it as an outsider would
# (cmake/pmvs_install.cmake). Label "install"; relocated_run renders, so also "gl".
add_test(NAME install.consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME install.relocated_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/relocated_run_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
if(TARGET pmvs_python)
  add_test(NAME install.python_module
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/python_module_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(install.python_module PROPERTIES LABELS "install;gl;python" TIMEOUT 300
    RESOURCE_LOCK pmvs_install)
  # A read-only prefix used by two ordinary users at once; about a minute on 2 cores.
  add_test(NAME install.readonly_users
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/readonly_users_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(install.readonly_users PROPERTIES LABELS "install;gl;python" TIMEOUT 600
    RESOURCE_LOCK pmvs_install SKIP_RETURN_CODE 77)
  # The .deb packages installed into this machine with apt, used, removed (skips without apt).
  add_test(NAME install.deb_packages
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_packages_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(install.deb_packages PROPERTIES LABELS "install;gl;python" TIMEOUT 600
    RESOURCE_LOCK pmvs_install SKIP_RETURN_CODE 77)
endif()
# They write the build tree's install_manifest.txt: one at a time.
set_tests_properties(install.consumer install.relocated_run PROPERTIES RESOURCE_LOCK pmvs_install)
set_tests_properties(install.consumer PROPERTIES LABELS "install" TIMEOUT 300)
set_tests_properties(install.relocated_run PROPERTIES LABELS "install;gl" TIMEOUT 300)
