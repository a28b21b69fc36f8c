find_package(GTest REQUIRED)
find_package(VISP QUIET)
include(GoogleTest)

# tests/unit/*_test.cc: pure math, no GL, label "unit".
# tests/gl/*_test.cc: need an off-screen GL context (MuJoCo rendering), label "gl".
# tests/viSP/*_test.cc: compare against ViSP 3.5, label "unit;visp".
function(pmvs_add_tests dir labels libs)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${_tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cc)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE PMVS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PMVS_BINARY="$<TARGET_FILE:pmvs>")
    add_dependencies(${name} pmvs)
    gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

pmvs_add_tests(unit "unit" "pmvs_math;pmvs_sim")
pmvs_add_tests(gl "gl" "pmvs_sim")
if(VISP_FOUND)
  file(GLOB _visp_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/visp/*_test.cc)
  pmvs_add_tests(visp "unit;visp" "pmvs_math;pmvs_sim;${VISP_LIBRARIES}")
  foreach(src ${_visp_tests})
    get_filename_component(name ${src} NAME_WE)
    target_include_directories(${name} PRIVATE ${VISP_INCLUDE_DIRS})
  endforeach()
else()
  message(WARNING "ViSP not found: the ViSP reference tests are not built")
endif()
