#pragma once
// Headless Chromium (Debian's `chromium`) loading a replay page: screenshots for keyframe
// strips and videos, and the page's DOM after it ran (the tests read its error log from it).
// Each call starts a fresh browser with its own temporary profile, no network services and
// software WebGL (SwiftShader), so it runs on a machine without a GPU or a display.
#include <filesystem>
#include <string>

namespace ogmp::viewer {

// $OGMP_CHROMIUM, else the first of chromium, chromium-browser, google-chrome on PATH; throws
// ogmp::Error saying how to install it when there is none.
std::filesystem::path find_chromium();

// file://PATH#HASH, PATH made absolute and percent-encoded.
std::string file_url(const std::filesystem::path& page, const std::string& hash);

// Loads `page` (with the URL hash `hash`) in a width x height window, writes a PNG of it and
// returns the page's DOM as serialised after it loaded and its scripts ran (one browser run).
std::string screenshot(const std::filesystem::path& page, const std::string& hash, int width,
                       int height, const std::filesystem::path& png);

// What a replay page's DOM says went wrong: "" if it finished drawing (body data-ready) and
// logged no error or warning, else the page's log (#console-errors) or "did not finish".
std::string replay_page_problems(const std::string& dom);

}  // namespace ogmp::viewer
