#pragma once
// The CPG lab: one self-contained HTML page (`cpgwalk lab`) that runs the package's own CPG code
// (src/cpg, src/control/controllers.cpp) compiled to WebAssembly by Emscripten
// (src/lab/wasm/lab_api.cpp; the build embeds its JavaScript, with the wasm inlined as base64,
// as kLabModuleJs). Nothing is fetched: the module, the script and the parameters are in the
// page.
//
// The page has sliders for Table II's u0, beta, tau, tau', w_ef, the cross weights and the
// feedback gains, initialised from the resolved parameters; it plots the four NO outputs
// (theta_hat = y_e - y_f) of a live run on a 2D canvas, draws Matsuoka's oscillation region
// with w_ef in it and shows Matsuoka's predicted period beside the simulated ones, all computed
// by the module. Element #period holds the network period as `cpgwalk cpg --summary` prints it
// (calcNetworkPeriod, formatPeriodValue). A query string "?cpg.tau=0.12&feedback.k_h=3" sets
// numeric keys (as --set does) before the first run; "standin=1" ticks the stand-in feedback. Any
// JavaScript error is written into the page (#errors) and the title starts with "ERROR"; a computed
// summary sets the title to "cpgwalk lab ok period=<period>".

#include <stdexcept>
#include <string>

#include "cpg/summary.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// the program was built without Emscripten: what() says to install it
class LabUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// how every lab page begins: `cpgwalk lab --out` replaces only a file that begins so (or with
// --force)
constexpr const char* kLabPageStart =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>cpgwalk lab</title>";

// the build compiled the lab's module (Emscripten's em++ was found)
bool hasLabModule();

struct LabOptions {
  double duration = kCpgRunDuration;  // the run the page's periods are measured on [s]
  std::string title;                  // shown on the page: the version and the parameters
};

// The page for the parameters p; throws LabUnavailable when the module was not built.
std::string makeLabHtml(const Params& p, const LabOptions& o);

}  // namespace cpgwalk
