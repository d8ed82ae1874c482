#pragma once
// The interactive view of a walk: one self-contained HTML file (`cpgwalk view`).
//
// The page holds three.js and its OrbitControls (read from Debian's libjs-three and inlined,
// nothing is fetched from a network) and the run's data (the stick-figure points, hip angles,
// NO outputs and normal forces, every `frame_dt` s). With WebGL it draws the robot in 3D;
// without (a browser or a headless Chromium with no GPU and no SwiftShader) it draws a side
// view (x-z) and a top view (x-y) on a 2D canvas instead. Both draw the left leg blue and the
// right orange, the loaded contact points and the normal ground forces as arrows, on a ground
// along the whole walk marked every 10 cm and numbered every metre; follow keeps the robot in
// the middle and the marks pass under it. A banner and the page title give the outcome
// (view/outcome.hpp). Controls: play/pause, a time slider, playback speed, follow, camera orbit
// (3D); keys space (play/pause), left/right arrow (one frame back/forward, paused), + and -
// (speed). Three small plots show a 5 s window around the current time with a cursor at it.
//
// A URL hash "#t=2.0" opens the page paused at that time, "#view=2d" forces the 2D view (both:
// "#t=2.0&view=2d"). Any JavaScript error is written into the page (element #errors) and its
// title starts with "ERROR". The body's attributes say what is shown, for the viewer's test:
// data-renderer ("webgl" or "2d"), data-drawn ("t=<time>" of the frame drawn last),
// data-playing ("yes" or "no") and data-speed.

#include <filesystem>
#include <string>

#include "tools/run_log.hpp"
#include "view/outcome.hpp"

namespace cpgwalk {

struct ViewerOptions {
  double frame_dt = 0.02;      // time between embedded frames [s]
  double contact_force = 1.0;  // a foot with more normal force is loaded [N]
  std::string run_name;        // the page title's, e.g. run/walk.csv
  std::string title;           // shown on the page, e.g. the run and its version
  ViewOutcome outcome;         // the banner
};

// the pages' first script (the placeholder @ERRORS@): every uncaught error and unhandled
// rejection into window.pageErrors, the page's title "ERROR: <the first>" (what the tests read)
// and the element with id "errors"
extern const char* const kPageErrorScript;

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
