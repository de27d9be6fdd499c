cmake_minimum_required(VERSION 3.25)
project(LEAP VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: LBM kernels are useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LEAP_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
# Warnings are errors in development and CI builds (./make.sh test), not in a user's build: a newer
# compiler's new warning, or a false one in a library header, must not stop a user.
option(LEAP_WERROR "Treat compiler warnings as errors" OFF)
option(LEAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The fuzz targets of tests/fuzz/ (libFuzzer: needs clang; ./make.sh fuzz configures build-fuzz/).
option(LEAP_FUZZ "Build the libFuzzer targets, everything instrumented (clang only)" OFF)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra)
# No errno from sqrt and friends: LEAP never reads errno, and a possible errno write keeps GCC from
# vectorising a kernel that takes a square root (the LES eddy viscosity).
add_compile_options(-fno-math-errno)
if(LEAP_WERROR)
  add_compile_options(-Werror)
endif()
if(LEAP_NATIVE)
  add_compile_options(-march=native)
  set(LEAP_ARCH_FLAGS "-O3 -march=native")
else()
  set(LEAP_ARCH_FLAGS "-O3 (portable x86-64)")
endif()
if(LEAP_SANITIZE)
  # -g1: line tables for the sanitizers' stack traces, without the variable tracking of full -g,
  # which took most of the sanitizer build's time on the large kernel templates.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LEAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LEAP_FUZZ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(assimp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(SUNDIALS REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)

add_subdirectory(lbm)
add_subdirectory(freesurface)
add_subdirectory(body)
add_subdirectory(drivers)

enable_testing()
add_subdirectory(tests)
add_subdirectory(validation)
