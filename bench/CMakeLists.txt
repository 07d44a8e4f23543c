# Benchmarks: run from a Release build; figures go into the issue notes.
add_executable(bench_foundation bench_foundation.cpp)
target_link_libraries(bench_foundation PRIVATE hexcmap::hexcmap hexcmap_warnings)
add_executable(bench_base_complex bench_base_complex.cpp)
target_link_libraries(bench_base_complex PRIVATE hexcmap::hexcmap hexcmap_warnings)
add_executable(bench_collapse bench_collapse.cpp)
target_link_libraries(bench_collapse PRIVATE hexcmap::hexcmap hexcmap_warnings)
add_executable(bench_align bench_align.cpp)
target_link_libraries(bench_align PRIVATE hexcmap::hexcmap hexcmap_warnings)
