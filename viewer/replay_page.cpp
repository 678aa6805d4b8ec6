#include "viewer/replay_page.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "viewer/page_template.hpp"

namespace ogmp::viewer {
namespace {

using nlohmann::json;

std::string base64(const std::string& in) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v =
        uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += digits[(v >> s) & 63];
  }
  if (i < in.size()) {
    uint32_t v = uint32_t(uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) v |= uint32_t(uint8_t(in[i + 1])) << 8;
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < in.size() ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string data_url(const std::string& js) {
  return "data:text/javascript;base64," + base64(js);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

void replace_once(std::string& page, const std::string& key, const std::string& value) {
  const size_t at = page.find(key);
  if (at == std::string::npos) throw Error("replay page template has no " + key);
  page.replace(at, key.size(), value);
}

}  // namespace

std::string replay_page(const json& replay, const ThreeJs& three) {
  // A data: module has no base URL, so three.module.js's relative import of three.core.js is
  // renamed to a bare specifier the import map resolves.
  const std::string module = replace_all(three.module, "'./three.core.js'", "'three/core'");
  if (module == three.module) {
    throw Error("three.js " + three.version + " at '" + three.dir.string() +
                "': build/three.module.js does not import './three.core.js' (this ogmp inlines "
                "three 0.187)");
  }
  const json imports = {
      {"imports",
       {{"three", data_url(module)},
        {"three/core", data_url(three.core)},
        {"three/addons/controls/OrbitControls.js", data_url(three.orbit_controls)}}}};
  // '<' only occurs inside JSON strings; escaped, no "</script>" can end the data block early.
  const std::string episode = replace_all(replay.dump(), "<", "\\u003c");
  std::string title =
      replay.value("task", "episode") + " - " + replay.value("robot", "") + " - ogmp replay";
  title = replace_all(replace_all(title, "&", "&amp;"), "<", "&lt;");

  std::string page(kReplayPageTemplate);
  replace_once(page, "%OGMP_TITLE%", title);
  replace_once(page, "%OGMP_IMPORTMAP%",
               "<script type=\"importmap\">" + imports.dump() + "</script>");
  replace_once(page, "%OGMP_EPISODE%", episode);
  return page;
}

void write_replay_page(const json& replay, const std::filesystem::path& out) {
  const ThreeJs three = load_three_js();
  write_file_atomic(out, replay_page(replay, three));
}

}  // namespace ogmp::viewer
