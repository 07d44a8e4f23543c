# Self-checking examples: each prints its counts and exits non-zero when a
# count differs from the known value.  CTest runs them.
foreach(example 01_hex_map 02_singularity 03_base_complex 04_align)
  add_executable(example_${example} ${example}/main.cpp)
  target_link_libraries(example_${example} PRIVATE hexcmap::hexcmap hexcmap_warnings)
  if(HEXCMAP_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND example_${example})
  endif()
endforeach()
