#pragma once
// TSPLIB (EUC_2D) import as a min-max mTSP mission: depot = node 1, `agents` agents at the depot
// sharing one capability, every other node a task of duration 0, v_max = 1, closed tours.
// Distances stay real-valued (unrounded), as the best-known values in benchmarks/mtsp.
#include <string>

#include "glocal_core/mission.h"

namespace glocal {

Mission loadTsplib(const std::string& path, int agents);
Mission parseTsplib(const std::string& text, const std::string& source, int agents);

}  // namespace glocal
