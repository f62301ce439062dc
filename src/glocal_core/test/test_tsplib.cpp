#include <gtest/gtest.h>

#include "glocal_core/mission_error.h"
#include "glocal_core/tsplib.h"

using namespace glocal;

namespace {
const char* kTiny =
    "NAME : tiny\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n"
    "1 0 0\n2 3 4\n3 -3 4\n4 0.5 0.25\nEOF\n";
}

TEST(Tsplib, DepotAgentsAndTasks) {
  const Mission m = parseTsplib(kTiny, "tiny.tsp", 3);
  EXPECT_EQ(m.name, "tiny");
  EXPECT_EQ(m.v_max, 1.0);
  EXPECT_TRUE(m.return_to_start);
  ASSERT_EQ(m.agents.size(), 3u);
  for (const auto& a : m.agents) {
    EXPECT_EQ(a.position.x, 0.0);
    EXPECT_EQ(a.position.y, 0.0);
  }
  ASSERT_EQ(m.tasks.size(), 3u);
  EXPECT_EQ(m.tasks[0].name, "node_2");
  EXPECT_EQ(m.tasks[2].position.x, 0.5);  // coordinates stay real-valued
  EXPECT_EQ(m.tasks[1].duration_s, 0.0);
}

TEST(Tsplib, RejectsOtherEdgeTypesAndBadRows) {
  std::string geo = kTiny;
  geo.replace(geo.find("EUC_2D"), 6, "GEO");
  EXPECT_THROW(parseTsplib(geo, "geo.tsp", 2), MissionError);
  EXPECT_THROW(parseTsplib("EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 x 1\n", "row.tsp", 2),
               MissionError);
  EXPECT_THROW(parseTsplib(kTiny, "tiny.tsp", 0), MissionError);
  std::string dim = kTiny;
  dim.replace(dim.find("DIMENSION : 4"), 13, "DIMENSION : 9");
  try {
    parseTsplib(dim, "dim.tsp", 2);
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.field(), "DIMENSION");
    EXPECT_EQ(e.value(), "9");
  }
}
