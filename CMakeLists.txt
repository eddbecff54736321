cmake_minimum_required(VERSION 3.25)
project(wavesph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WAVESPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WAVESPH_NATIVE "Optimise for the build machine (-march=native)" ON)
option(WAVESPH_BUILD_TESTS "Build the tests" ON)
option(WAVESPH_BUILD_BENCH "Build the benchmarks" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_compile_options(-Wall -Wextra -Werror)
# Every expression is rounded as written: no contraction of a*b + c into a fused multiply-add, which GCC
# otherwise forms wherever -march allows and its passes happen to see the pattern. So the bits of a run
# depend on the arithmetic written, not on inlining or on the machine's FMA units: a restructured loop
# that does the same arithmetic gives the same bits, and so do the native, generic and sanitizer builds.
add_compile_options(-ffp-contract=off)
if(WAVESPH_NATIVE AND NOT WAVESPH_SANITIZE)
  add_compile_options(-march=native)
endif()
if(WAVESPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
if(WAVESPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WAVESPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
