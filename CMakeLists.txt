cmake_minimum_required(VERSION 3.25)
project(apfstar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(APFSTAR_NATIVE "Generate code for this machine's CPU (-march=native); for benchmarks" OFF)
option(APFSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(APFSTAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(APFSTAR_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(APFSTAR_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)  # the baselines (src/baselines/)
# urdfdom (URDF robots, src/io/urdf_file.cpp): Debian ships its pkg-config file, not a CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # urdfdom's XML reader, used directly too

# Warnings are errors, for our own targets only.
set(APFSTAR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)

add_library(apfstar_options INTERFACE)
target_compile_options(apfstar_options INTERFACE ${APFSTAR_WARNINGS})
# Nothing reads errno after a math call or traps on a floating-point exception. Without these,
# every std::sqrt keeps a scalar errno path and a select on a comparison counts as control flow,
# so the pair loop's distances (distance.hpp) do not vectorize. Neither changes a value computed.
target_compile_options(apfstar_options INTERFACE -fno-math-errno -fno-trapping-math)
if(APFSTAR_NATIVE)
  # g++ 12 reports a false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's
  # Householder code is inlined; the portable build keeps the warning.
  target_compile_options(apfstar_options INTERFACE -march=native -Wno-maybe-uninitialized)
endif()
if(APFSTAR_FUZZ)
  # Coverage instrumentation of everything the fuzz targets reach.
  target_compile_options(apfstar_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(APFSTAR_SANITIZE)
  target_compile_options(apfstar_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Debug (the asan preset) at -O1, as AddressSanitizer advises: the suite runs several times faster
  # than at -O0, with Debug's assertions kept. g++ 12 then reports a false -Wmaybe-uninitialized
  # inside libstdc++'s <regex>, so that one warning is off here (the release build keeps it).
  # -g1 keeps the line tables the sanitizers' stack traces print and drops the rest of the debug
  # information, which cut a file's compile time by about a fifth.
  target_compile_options(apfstar_options INTERFACE $<$<CONFIG:Debug>:-O1> $<$<CONFIG:Debug>:-g1>
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(apfstar_options INTERFACE -fsanitize=address,undefined)
endif()

# The library: one folder per concept under src/ and include/apfstar/.
file(GLOB_RECURSE APFSTAR_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(apfstar_lib STATIC ${APFSTAR_SOURCES})
target_include_directories(apfstar_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(apfstar_lib PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json apfstar_options)
target_compile_definitions(apfstar_lib PUBLIC APFSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The browser viewer's page (three.js bundled at build time), compiled into apfstar_lib.
add_subdirectory(viewer)
# OMPL's headers as SYSTEM (they warn); link only libompl itself: the Boost libraries its config
# lists are development names that Debian's runtime packages lack, and libompl brings them.
list(GET OMPL_LIBRARIES 0 APFSTAR_OMPL_LIBRARY)
target_include_directories(apfstar_lib SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(apfstar_lib PRIVATE ${APFSTAR_OMPL_LIBRARY} PkgConfig::URDFDOM PkgConfig::TINYXML)

# The command-line tool.
file(GLOB APFSTAR_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/apfstar/*.cpp)
add_executable(apfstar ${APFSTAR_APP_SOURCES})
target_link_libraries(apfstar PRIVATE apfstar_lib CLI11::CLI11)

if(APFSTAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(APFSTAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(APFSTAR_FUZZ)
  add_subdirectory(fuzz)
endif()
