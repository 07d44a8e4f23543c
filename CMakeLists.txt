cmake_minimum_required(VERSION 3.22)
project(hexcmap VERSION 0.1.0 LANGUAGES CXX)

# ---- options -------------------------------------------------------------
option(HEXCMAP_BUILD_TESTS     "Build the GoogleTest / RapidCheck suite" ON)
option(HEXCMAP_BUILD_EXAMPLES  "Build the self-checking examples" ON)
option(HEXCMAP_BUILD_BENCH     "Build the Google Benchmark programs" ON)
option(HEXCMAP_BUILD_FUZZERS   "Build libFuzzer targets (needs clang)" OFF)
option(HEXCMAP_SANITIZE        "Build with AddressSanitizer + UBSan" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(HEXCMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies --------------------------------------------------------
find_package(CGAL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB CONFIG REQUIRED)

# Common warnings for the project's own targets.
add_library(hexcmap_warnings INTERFACE)
target_compile_options(hexcmap_warnings INTERFACE -Wall -Wextra -Wpedantic)

# ---- library modules (one target per module, dependencies one way) -------
#   io  ->  cmap  <-  singularity  <-  report ; quality is used by all
add_subdirectory(src)

# ---- command-line tool ---------------------------------------------------
add_executable(hexcmap_cli src/tools/hexcmap.cpp src/tools/cli.cpp src/tools/reports.cpp src/tools/table.cpp)
set_target_properties(hexcmap_cli PROPERTIES OUTPUT_NAME hexcmap)
target_link_libraries(hexcmap_cli PRIVATE hexcmap_align hexcmap_reparam hexcmap_report hexcmap_io hexcmap_generate hexcmap_view CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb hexcmap_warnings)

if(HEXCMAP_BUILD_TESTS)
  enable_testing()
endif()
if(HEXCMAP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HEXCMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXCMAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HEXCMAP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
