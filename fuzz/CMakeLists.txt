# libFuzzer targets for the readers.  Needs clang (CXX=clang++).
#
# Included by the top-level CMakeLists with -DHEXCMAP_BUILD_FUZZERS=ON, or
# configured on its own (what fuzz/run.sh does) so that fuzzing needs neither
# CGAL nor the other modules:  cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.22)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(hexcmap_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  endif()
  add_library(hexcmap_warnings INTERFACE)
  target_compile_options(hexcmap_warnings INTERFACE -Wall -Wextra -Wpedantic)
  # Only for its source list: the fuzzers build their own instrumented copy.
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src/core core EXCLUDE_FROM_ALL)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src/io io EXCLUDE_FROM_ALL)
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzzers need clang: configure with CXX=clang++ "
                      "(found ${CMAKE_CXX_COMPILER_ID}).")
endif()

# The io sources again, instrumented for coverage and sanitizers: libFuzzer
# needs the code under test compiled with -fsanitize=fuzzer-no-link.
get_target_property(io_sources hexcmap_io SOURCES)
get_target_property(io_dir hexcmap_io SOURCE_DIR)
list(TRANSFORM io_sources PREPEND "${io_dir}/")
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_library(hexcmap_io_fuzz STATIC ${io_sources})
target_include_directories(hexcmap_io_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_compile_options(hexcmap_io_fuzz PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
target_link_libraries(hexcmap_io_fuzz PRIVATE hexcmap_warnings)

foreach(name fuzz_medit fuzz_vtk)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_libraries(${name} PRIVATE hexcmap_io_fuzz hexcmap_warnings)
endforeach()
