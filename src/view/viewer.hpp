#pragma once
// The interactive view of a walk: one self-contained HTML file (`cpgwalk view`).
//
// The page holds three.js and its OrbitControls (read from Debian's libjs-three and inlined,
// nothing is fetched from a network) and the run's data (the stick-figure points, hip angles,
// NO outputs and normal forces, every `frame_dt` s). It draws the robot on a gridded ground,
// the left leg blue and the right orange, the loaded contact points and the normal ground
// forces as arrows; it has play/pause, a time slider, playback speed, camera orbit and follow,
// and three small plots with a cursor at the current time.
//
// A URL hash "#t=2.0" opens the page paused at that time. Any JavaScript error is written
// into the page (element #errors) and its title starts with "ERROR"; a drawn frame sets the
// title to "cpgwalk view ok t=<time>", which the viewer's test reads with a headless browser.

#include <filesystem>
#include <string>

#include "tools/run_log.hpp"

namespace cpgwalk {

struct ViewerOptions {
  double frame_dt = 0.02;      // time between embedded frames [s]
  double contact_force = 1.0;  // a foot with more normal force is loaded [N]
  std::string title;           // shown on the page, e.g. the run and its version
};

// the pieces of a self-contained page (this one and the lab's, lab/lab.hpp):
// text safe inside an HTML <script> element ("</" written "<\/")
std::string makeScriptSafe(std::string s);
// s as a JSON string literal
std::string makeJsonString(const std::string& s);
// the first `key` of `page` replaced by `value`
void replacePlaceholder(std::string& page, const std::string& key, const std::string& value);

// the folder of Debian's libjs-three (override: environment variable CPGWALK_THREE_DIR)
std::filesystem::path getThreeJsDir();

// The page for a walk log; throws OutputError if the log is not a walk log or three.js is
// missing (naming the file and the package to install).
std::string makeViewerHtml(const RunLog& log, const ViewerOptions& o);

}  // namespace cpgwalk
