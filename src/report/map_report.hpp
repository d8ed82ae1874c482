#pragma once
// The report's fragments of the analysis maps (`analysis_maps` writes <map>.md beside each
// CSV): what each map found, in sentences with its numbers, and its figure's link.

#include <string>

#include "analysis/map.hpp"
#include "analysis/push.hpp"
#include "analysis/walk_maps.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// a walk map's fragment (walks of `duration` s with parameters p)
std::string calcWalkMapFragment(const WalkMap& m, const MapTable& t, const Params& p,
                                double duration);
// the push map's fragment
std::string calcPushFragment(const MapTable& t, const PushMap& pm);

}  // namespace cpgwalk
