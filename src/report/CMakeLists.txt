# report: whole-mesh analyses behind plain interfaces, for the CLI.
add_library(hexcmap_report mesh_info.cpp base_complex_info.cpp sheets_info.cpp)
target_include_directories(hexcmap_report PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_report PUBLIC hexcmap_quality hexcmap_core
                      PRIVATE hexcmap_sheets hexcmap_base_complex hexcmap_singularity hexcmap_cmap hexcmap_warnings)
