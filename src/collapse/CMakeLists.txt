# collapse: hex sheet removal as dart operations, and sheet splitting; checked
# and rolled back.
add_library(hexcmap_collapse collapse.cpp merged_surface.cpp refine.cpp)
target_include_directories(hexcmap_collapse PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_collapse PUBLIC hexcmap_sheets PRIVATE hexcmap_quality hexcmap_warnings)
