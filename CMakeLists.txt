cmake_minimum_required(VERSION 3.18)
project(pmvs VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Off by default: the binary runs on any x86-64 CPU, and the moment kernels pick AVX2 or AVX-512
# at start-up (src/core/simd_dispatch.h). ON compiles everything for this CPU only.
option(PMVS_NATIVE "Compile for this CPU only (-march=native)" OFF)
option(PMVS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PMVS_BUILD_TESTS "Build the tests" ON)
option(PMVS_BUILD_BENCH "Build the benchmarks" ON)
option(PMVS_BUILD_PYTHON "Build the Python module (python/, docs/python.md) when pybind11 and Python 3's development files are found" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# GCC 12 reports false positives inside its own AVX-512 headers when Eigen is vectorised.
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(PMVS_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native PMVS_HAS_MARCH_NATIVE)
  if(PMVS_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
if(PMVS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
# Image files through libpng and libjpeg (src/io/png_codec.h, jpeg_decode.h); OpenCV is only a
# reference in some tests and the benchmarks (tests/CMakeLists.txt, bench/CMakeLists.txt).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

# Every .cc under a pipeline folder is part of that layer: adding a feature or a servo law
# is one new file (plus one registry line), never an edit here.
macro(pmvs_sources out)
  set(${out})
  foreach(dir ${ARGN})
    file(GLOB _s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cc)
    list(APPEND ${out} ${_s})
  endforeach()
endmacro()

# Math core: images, moments, features, interaction matrices. No MuJoCo, no GL.
pmvs_sources(PMVS_MATH_SRC core moments features)
# The moment kernels (src/moments/moment_kernels.h), one file per instruction set, each with its
# own flags; -ffp-contract=off so that no compiler-made FMA changes the canonical order. On other
# CPUs than x86-64 only the scalar set is built.
set(_k ${CMAKE_CURRENT_SOURCE_DIR}/src/moments)
set(_c ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
set_source_files_properties(${_k}/kernels_scalar.cc ${_c}/dark_background.cc
  ${_c}/plane_raster_scalar.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(PMVS_X86_KERNELS ON)
  # GCC 12 warns inside its own avx512fintrin.h (_mm512_extractf64x4_pd's undefined source).
  set(_k512_warn $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized>)
  set_source_files_properties(${_k}/kernels_avx2.cc PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(${_k}/kernels_avx512_bw.cc PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-mavx512f;-mavx512bw;-ffp-contract=off;${_k512_warn}")
  set_source_files_properties(${_k}/kernels_avx512_vnni.cc PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-mavx512f;-mavx512bw;-mavx512vnni;-ffp-contract=off;${_k512_warn}")
  # The plane raster's row loops (src/core/plane_raster_kernels.h), bit-identical like the above.
  set_source_files_properties(${_c}/plane_raster_avx2.cc PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(${_c}/plane_raster_avx512.cc PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-mavx512f;-ffp-contract=off;${_k512_warn}")
  # The direct laws' filter and projection loops (src/features/dense_kernels.h).
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/features/kernels_avx2_dense.cc
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
else()
  list(REMOVE_ITEM PMVS_MATH_SRC ${_k}/kernels_avx2.cc ${_k}/kernels_avx512_bw.cc
    ${_k}/kernels_avx512_vnni.cc ${CMAKE_CURRENT_SOURCE_DIR}/src/features/kernels_avx2_dense.cc
    ${_c}/plane_raster_avx2.cc ${_c}/plane_raster_avx512.cc)
endif()
add_library(pmvs_math STATIC ${PMVS_MATH_SRC})
if(PMVS_X86_KERNELS)
  target_compile_definitions(pmvs_math PRIVATE PMVS_X86_KERNELS=1)
endif()
# Installed headers live in include/pmvs/<layer>/ and include each other as "layer/x.h".
target_include_directories(pmvs_math PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pmvs>)
target_link_libraries(pmvs_math PUBLIC Eigen3::Eigen)
# Eigen's memory layout (heap and member alignment) follows the instruction set it is compiled
# for: a program built with other -m flags than the library (an installed pmvs's consumer, or a
# file built for another SIMD level) would free Eigen's aligned blocks with the wrong allocator.
# Pinning both bounds makes the layout the same under any flags, for pmvs and for its consumers.
target_compile_definitions(pmvs_math PUBLIC EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=64)
if(PMVS_SANITIZE)
  # Instrumented libraries call the sanitizers' runtimes: a program linking them, in this tree or
  # through find_package(pmvs) from a sanitized install, must link those runtimes too.
  target_link_options(pmvs_math INTERFACE -fsanitize=address,undefined)
endif()

# Testbed and loop: rendering, robot, control laws, scenarios, io.
pmvs_sources(PMVS_SIM_SRC render robot control perturb schema scenario io plant loop campaign)
# The built-in default scenario is scenarios/paper_sim_6dof.yaml itself.
set(_default_yaml ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/paper_sim_6dof.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_default_yaml})
file(READ ${_default_yaml} PMVS_DEFAULT_SCENARIO)
configure_file(src/scenario/scenario_defaults.cc.in ${CMAKE_CURRENT_BINARY_DIR}/scenario_defaults.cc @ONLY)
list(APPEND PMVS_SIM_SRC ${CMAKE_CURRENT_BINARY_DIR}/scenario_defaults.cc)
add_library(pmvs_sim STATIC ${PMVS_SIM_SRC})
target_include_directories(pmvs_sim PRIVATE ${EGL_INCLUDE_DIRS})
target_compile_definitions(pmvs_sim PRIVATE PMVS_VERSION="${PROJECT_VERSION}")
target_link_libraries(pmvs_sim PUBLIC pmvs_math mujoco::mujoco PkgConfig::OSMESA ${CMAKE_DL_LIBS}
  PNG::PNG JPEG::JPEG yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)

# The Python module (python/) links both libraries into a shared object.
set_target_properties(pmvs_math pmvs_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

pmvs_sources(PMVS_APP_SRC app)
add_executable(pmvs ${PMVS_APP_SRC})
target_link_libraries(pmvs PRIVATE pmvs_sim CLI11::CLI11)
# Command-line parsing needs no -O3, and CLI11 is slow to compile.
target_compile_options(pmvs PRIVATE -O1)

include(cmake/pmvs_install.cmake)

if(PMVS_BUILD_PYTHON)
  # Debian's interpreter, the one with numpy (docs/python.md), not whatever python3 is first.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 or Python 3's development files not found: no Python module")
  endif()
endif()
# After the Python module: its package, python3-pmvs, exists when the module is built.
include(cmake/pmvs_package.cmake)

if(PMVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PMVS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
