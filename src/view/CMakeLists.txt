# view: `hexcmap view`, a self-contained HTML page of a mesh's structure.
# Plain arrays in (report/, geometry/); no CGAL here.  The page's script,
# style and template (page/) and three.js (Debian's libjs-three: the
# minified build and OrbitControls) are embedded as bytes at build time.
set(HEXCMAP_THREE_DIR /usr/share/javascript/three CACHE PATH "Folder of three.js (Debian package libjs-three)")
set(three_js ${HEXCMAP_THREE_DIR}/three.min.js)
set(orbit_js ${HEXCMAP_THREE_DIR}/examples/js/controls/OrbitControls.js)
set(three_revision "")
if(EXISTS ${three_js} AND EXISTS ${orbit_js})
  file(STRINGS ${three_js} revision_line REGEX "REVISION=\"[0-9]+\"" LIMIT_COUNT 1)
  string(REGEX MATCH "REVISION=\"([0-9]+)\"" _ "${revision_line}")
  set(three_revision ${CMAKE_MATCH_1})
  foreach(js ${three_js} ${orbit_js})
    file(READ ${js} text)
    string(TOLOWER "${text}" text)
    string(FIND "${text}" "</script" at1)
    string(FIND "${text}" "<!--" at2)
    if(NOT at1 EQUAL -1 OR NOT at2 EQUAL -1)
      message(FATAL_ERROR "${js} holds </script or <!--: it cannot be inlined in a page")
    endif()
  endforeach()
  message(STATUS "hexcmap view: three.js r${three_revision} from ${HEXCMAP_THREE_DIR}")
else()
  message(WARNING "three.js not found in ${HEXCMAP_THREE_DIR} (Debian package libjs-three): "
                  "`hexcmap view` will say so instead of writing pages")
endif()

set(page_parts ${CMAKE_CURRENT_SOURCE_DIR}/page/page.html ${CMAKE_CURRENT_SOURCE_DIR}/page/errors.js
               ${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.js
               ${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.css)
set(embedded "page.html=${CMAKE_CURRENT_SOURCE_DIR}/page/page.html|errors.js=${CMAKE_CURRENT_SOURCE_DIR}/page/errors.js|viewer.js=${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.js|viewer.css=${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.css|three.min.js=${three_js}|OrbitControls.js=${orbit_js}")
set(depends ${page_parts})
if(three_revision)
  list(APPEND depends ${three_js} ${orbit_js})
endif()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/resources.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/resources.cpp "-DINPUTS=${embedded}"
          -DREVISION=${three_revision} -DTHREE_DIR=${HEXCMAP_THREE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${depends} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the page's script, style and three.js"
  VERBATIM)

add_library(hexcmap_view page.cpp ${CMAKE_CURRENT_BINARY_DIR}/resources.cpp)
target_include_directories(hexcmap_view PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexcmap_view PUBLIC hexcmap_report hexcmap_io
                      PRIVATE hexcmap_geometry nlohmann_json::nlohmann_json hexcmap_warnings)
