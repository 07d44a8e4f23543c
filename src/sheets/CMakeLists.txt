# sheets: hex sheets, base-complex sheets, candidates and ranking (§4.1-4.3).
add_library(hexcmap_sheets sheets.cpp)
target_include_directories(hexcmap_sheets PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_sheets PUBLIC hexcmap_base_complex PRIVATE hexcmap_warnings)
