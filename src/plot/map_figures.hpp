#pragma once
// The figures of the analysis maps (`analysis_maps`, `make analysis`), drawn from their CSVs:
// a walk map's (1-D: speed and cost of transport against the value, the outcome as the marker;
// 2-D: heat maps of its colour measure and of the cost of transport, the cells that fall grey)
// and the push map's (the outcome at each phase and impulse, one panel per direction).

#include <filesystem>

#include "analysis/map.hpp"
#include "analysis/push.hpp"
#include "analysis/walk_maps.hpp"
#include "plot/figure.hpp"

namespace cpgwalk {

// a walk map's figure from its table `t` and its CSV `csv` (walks of `duration` s)
Figure makeWalkMapFigure(const WalkMap& m, const MapTable& t, double duration,
                         const std::filesystem::path& csv);
// the push map's figure from its CSV `csv`
Figure makePushFigure(const PushMap& pm, const std::filesystem::path& csv);

}  // namespace cpgwalk
