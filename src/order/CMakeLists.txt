# order: the orders of removal by collapse (the greedy loop of §4.1, the
# beam search over removal orders), on the collapse module's operations.
add_library(hexcmap_order removal_order.cpp)
target_include_directories(hexcmap_order PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_order PUBLIC hexcmap_collapse PRIVATE hexcmap_warnings)
