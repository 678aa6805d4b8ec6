# The replay viewer: recordings of what the engine computed (link poses per step, the scene's
# geometry), self-contained three.js pages of them, and pictures taken in headless Chromium.
# Uses common and engine types; knows nothing of rl.
# The page (viewer/page/replay.html) is compiled in, so `ogmp` writes pages from any folder.
set(OGMP_VIEWER_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/page/replay.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OGMP_VIEWER_PAGE})
file(READ ${OGMP_VIEWER_PAGE} OGMP_VIEWER_PAGE_TEXT)
configure_file(page_template.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer/page_template.hpp @ONLY)

# Where the set-up installs the npm package `three` (tools/bootstrap.sh); $OGMP_THREE_DIR
# overrides it at run time.
set(OGMP_THREE_DIR "${CMAKE_BINARY_DIR}/viewer/node_modules/three" CACHE PATH "The npm package three, inlined into replay pages")

add_library(ogmp_viewer
  scene_geometry.cpp
  replay_recording.cpp
  replay_file.cpp
  three_js.cpp
  replay_page.cpp
  png_image.cpp
  headless_browser.cpp
  replay_images.cpp
)
add_library(ogmp::viewer ALIAS ogmp_viewer)
target_include_directories(ogmp_viewer PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ogmp_viewer PUBLIC ogmp::engine ogmp::common nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
# Only three_js.cpp sees the path (compiler-cache hits across checkouts, as OGMP_ASSET_DIR).
set_source_files_properties(three_js.cpp PROPERTIES COMPILE_DEFINITIONS OGMP_THREE_DIR="${OGMP_THREE_DIR}")
