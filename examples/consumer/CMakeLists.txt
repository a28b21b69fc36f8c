# A project outside pmvs that uses its installed libraries:
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build /tmp/consumer && /tmp/consumer/pmvs_consumer IMAGE [FX FY CX CY]
# tests/install/consumer_test.sh builds it against a temporary install.
cmake_minimum_required(VERSION 3.18)
project(pmvs_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# pmvs::math computes the moments (Eigen only); pmvs::sim brings the image reader that
# `pmvs moments` uses (OpenCV), so both agree on how a file becomes gray levels.
find_package(pmvs 0.1 REQUIRED COMPONENTS math sim)
add_executable(pmvs_consumer main.cc)
target_link_libraries(pmvs_consumer PRIVATE pmvs::math pmvs::sim)
