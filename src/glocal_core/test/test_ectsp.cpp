// The ECTSP extensions of the mission model (docs/design.md §14): the benchmark's reader, the
// objective, precedence and its validation, and the YAML keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numeric>

#include "glocal_core/ectsp.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/plan_cost.h"

using namespace glocal;

namespace {
// Two cities linked by precedence (city 0 before city 1) that only salesperson 1 can do both of.
EctspTables small() {
  EctspTables t;
  t.cities = "City X Y Duration Color Precede\r\n 0 30 40 7 0 1\r\n 1 30 0 3 1 -1\r\n";
  t.depots = "destinationDepot X Y\r\n 0 100 100\r\n 1 0 40\r\n";  // the nearer one second
  t.salespersons = "Salesperson X Y Color Velocity sourceDepot\r\n 0 0 0 0 10 0\r\n 1 100 0 0 1 5 0\r\n";
  t.cities_source = "Cities_s.txt";
  t.depots_source = "Depots_s.txt";
  t.salespersons_source = "Salespersons_s.txt";
  return t;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const MissionError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Ectsp, ReadsTheTablesAsAMission) {
  const Mission m = parseEctsp(small(), "small");
  EXPECT_EQ(m.capabilities, (std::vector<std::string>{"color_0", "color_1"}));
  ASSERT_EQ(m.tasks.size(), 2u);
  EXPECT_EQ(m.tasks[0].name, "city_0");
  EXPECT_EQ(m.tasks[0].before, std::vector<int>{1});  // Precede: the city visited after this one
  EXPECT_TRUE(m.tasks[1].before.empty());
  EXPECT_EQ(m.tasks[1].capability, 1);
  ASSERT_EQ(m.agents.size(), 2u);
  EXPECT_EQ(m.agents[1].name, "salesperson_1");
  EXPECT_EQ(m.agents[1].capabilities, 0b11u);  // two colours: Velocity and sourceDepot are the last two fields
  EXPECT_EQ(m.agents[1].speed, 5.0);
  EXPECT_EQ(m.v_max, 10.0);
  ASSERT_EQ(m.depots.size(), 2u);
  EXPECT_EQ(m.depots[0].y, 100.0);
  EXPECT_EQ(m.objective.makespan, 1.0);
  EXPECT_EQ(m.objective.sum, 0.1);
}

TEST(Ectsp, ObjectiveMatchesAHandComputation) {
  const Mission m = parseEctsp(small(), "small");
  // salesperson_0, no cities: (0,0) to the nearest depot (0,40): 40 m at 10 m/s = 4 s.
  // salesperson_1 at 5 m/s: (100,0) -> city_0 (30,40): sqrt(70^2 + 40^2) / 5, + 7 s work;
  //   -> city_1 (30,0): 40 m / 5 = 8 s, + 3 s; -> nearest depot (0,40): 50 m / 5 = 10 s.
  const double s1 = std::sqrt(6500.0) / 5.0 + 7.0 + 8.0 + 3.0 + 10.0;
  const PlanCost c = planCost(m, {{}, {0, 1}});
  EXPECT_NEAR(c.route_s[0], 4.0, 1e-12);
  EXPECT_NEAR(c.route_s[1], s1, 1e-12);
  EXPECT_NEAR(c.makespan_s, s1, 1e-12);
  EXPECT_NEAR(c.sum_s, s1 + 4.0, 1e-12);
  EXPECT_NEAR(c.objective, s1 + 0.1 * (s1 + 4.0), 1e-12);  // 48.9369670...
  EXPECT_TRUE(precedenceViolations(m, {{}, {0, 1}}).empty());
  EXPECT_EQ(precedenceViolations(m, {{}, {1, 0}}).size(), 1u);  // out of order
  EXPECT_EQ(precedenceViolations(m, {{0}, {1}}).size(), 1u);    // not on one agent
}

TEST(Ectsp, InstanceZeroOptimumByExhaustiveSearch) {
  // 10 cities, 1 salesperson: every order with the one precedence pair kept, against the value
  // benchmarks/ectsp/README.md gives from an exact dynamic programme (79095.49; listed 79094.9,
  // "about +-1 from rounding") and the value of reading Precede the other way round (81968.21).
  const Mission m = loadEctsp(std::string(GLOCAL_ECTSP_DIR) + "/instance_0");
  ASSERT_EQ(m.tasks.size(), 10u);
  ASSERT_EQ(m.agents.size(), 1u);
  EXPECT_EQ(m.tasks[9].name, "city_9");
  EXPECT_EQ(m.tasks[9].before, std::vector<int>{3});
  std::vector<int> order(10);
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300, best_reversed = 1e300;
  std::vector<int> best_order;
  do {
    const auto at9 = std::find(order.begin(), order.end(), 9);
    const auto at3 = std::find(order.begin(), order.end(), 3);
    const double cost = planCost(m, {order}).objective;
    if (at9 < at3 && cost < best) {
      best = cost;
      best_order = order;
    }
    if (at3 < at9) best_reversed = std::min(best_reversed, cost);
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_NEAR(best, 79095.49, 0.01);
  EXPECT_NEAR(best_reversed, 81968.21, 0.01);
  EXPECT_TRUE(precedenceViolations(m, {best_order}).empty());
}

TEST(Ectsp, EveryBenchmarkInstanceReads) {
  const int cities[] = {10, 30, 50, 75, 100, 150, 200, 300, 400, 500};
  const int persons[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const int depots[] = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5};
  const int pairs[] = {1, 5, 5, 13, 6, 25, 14, 51, 60, 30};
  for (int k = 0; k < 10; ++k) {
    const std::string folder = std::string(GLOCAL_ECTSP_DIR) + "/instance_" + std::to_string(k);
    ASSERT_TRUE(isEctspFolder(folder)) << folder;
    const Mission m = loadEctsp(folder);
    int n_pairs = 0;
    for (const auto& t : m.tasks) n_pairs += static_cast<int>(t.before.size());
    EXPECT_EQ(static_cast<int>(m.tasks.size()), cities[k]) << k;
    EXPECT_EQ(static_cast<int>(m.agents.size()), persons[k]) << k;
    EXPECT_EQ(static_cast<int>(m.depots.size()), depots[k]) << k;
    EXPECT_EQ(n_pairs, pairs[k]) << k;  // the table of benchmarks/ectsp/README.md
    EXPECT_EQ(m.name, "instance_" + std::to_string(k));
  }
  EXPECT_FALSE(isEctspFolder(GLOCAL_MISSIONS_DIR));
}

// A folder is an instance by its one Cities_<k>.txt with a non-empty k: "Cities_.txt" names none.
TEST(Ectsp, AFolderNeedsOneCitiesTableWithAKey) {
  const std::string folder = ::testing::TempDir() + "glocal_ectsp_key";
  ASSERT_EQ(system(("rm -rf '" + folder + "' && mkdir -p '" + folder + "'").c_str()), 0);
  std::ofstream(folder + "/Cities_.txt") << "1\n";
  EXPECT_FALSE(isEctspFolder(folder));
  try {
    loadEctsp(folder);
    ADD_FAILURE() << "a folder with only Cities_.txt was read";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("0 Cities_<k>.txt files"), std::string::npos) << e.what();
  }
  std::ofstream(folder + "/Cities_3.txt") << "1\n";
  EXPECT_TRUE(isEctspFolder(folder));  // the folder test looks at the file names only
  ASSERT_EQ(system(("rm -rf '" + folder + "'").c_str()), 0);
}

TEST(Ectsp, MalformedTablesNameFileAndLine) {
  EctspTables t = small();
  t.cities = "City X Y Duration Color Precede\r\n 0 30 40 7 0 1\r\n 1 30 zero 3 1 -1\r\n";
  EXPECT_EQ(errorOf([&] { parseEctsp(t, "s"); }),
            "Cities_s.txt: line 3 = 'zero': not a number (expected 'City X Y Duration Color Precede')");
  t = small();
  t.cities = "City X Y Duration Color Precede\r\n 0 30 40 7 0\r\n";
  EXPECT_NE(errorOf([&] { parseEctsp(t, "s"); }).find("Cities_s.txt: line 2 = ' 0 30 40 7 0': expected"), std::string::npos);
  t = small();
  t.cities = "City X Y Duration Color Precede\r\n 0 30 40 7 0 5\r\n 1 30 0 3 1 -1\r\n";
  EXPECT_EQ(errorOf([&] { parseEctsp(t, "s"); }), "Cities_s.txt: line 2 = '5': Precede names no City of this file");
  t = small();
  t.cities = "City X Y Duration Color Precede\r\n 0 30 40 7 0 1\r\n 0 30 0 3 1 -1\r\n";
  EXPECT_EQ(errorOf([&] { parseEctsp(t, "s"); }), "Cities_s.txt: line 3 = '0': duplicate City ID");
  t = small();
  t.salespersons = "Salesperson X Y Color Velocity sourceDepot\r\n 0 0 0 0 0 0\r\n";
  EXPECT_EQ(errorOf([&] { parseEctsp(t, "s"); }).substr(0, 31), "Salespersons_s.txt: line 2 = '0");
  t = small();
  t.depots = "destinationDepot X Y\r\n";
  EXPECT_NE(errorOf([&] { parseEctsp(t, "s"); }).find("Depots_s.txt: (file)"), std::string::npos);
  t = small();
  t.cities = "City X Y Duration Color Precede\r\n 0 30 40 7 0 1\r\n 1 30 0 3 1 0\r\n";
  EXPECT_NE(errorOf([&] { parseEctsp(t, "s"); }).find("precedence cycle city_0 -> city_1 -> city_0"), std::string::npos);
  // salesperson 1 loses colour 1: nobody can do both linked cities.
  t = small();
  t.salespersons = "Salesperson X Y Color Velocity sourceDepot\r\n 0 0 0 0 10 0\r\n 1 100 0 1 5 0\r\n";
  EXPECT_NE(errorOf([&] { parseEctsp(t, "s"); }).find("no agent has every capability they need (color_0, color_1)"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadEctsp("/nonexistent/instance_3"); }).find("cannot open ECTSP instance folder"), std::string::npos);
}

namespace {
const char* kExtended = R"(mission: {name: ext, v_max: 2, objective: {makespan: 1, sum: 0.25}}
capabilities: [a, b]
agents:
  - {name: r0, position: [0, 0], capabilities: [a, b], speed: 4}
  - {name: r1, position: [9, 0], capabilities: [a]}
tasks:
  - {name: t0, position: [1, 0], capability: a, duration: 1, before: [t2]}
  - {name: t1, position: [2, 0], capability: a, duration: 1}
  - {name: t2, position: [3, 0], capability: b, duration: 1, before: [t1]}
depots: [[5, 5], [0, 8]]
)";
}  // namespace

TEST(MissionExtensions, YamlKeysReadAndWriteBack) {
  const Mission m = parseMission(kExtended, "ext.yaml");
  EXPECT_EQ(m.tasks[0].before, std::vector<int>{2});  // a forward name
  EXPECT_EQ(m.tasks[2].before, std::vector<int>{1});
  EXPECT_EQ(m.speedOf(0), 4.0);
  EXPECT_EQ(m.speedOf(1), 2.0);  // v_max
  EXPECT_EQ(m.depots.size(), 2u);
  EXPECT_EQ(m.objective.sum, 0.25);
  const Mission again = parseMission(missionToYaml(m), "again.yaml");
  EXPECT_EQ(missionToYaml(again), missionToYaml(m));
  EXPECT_EQ(again.tasks[2].before, std::vector<int>{1});
  EXPECT_EQ(again.agents[0].speed, 4.0);
  EXPECT_EQ(again.depots[1].y, 8.0);
  // A mission without the extensions writes none of their keys (older files keep their text).
  const std::string plain = missionToYaml(loadMission(std::string(GLOCAL_MISSIONS_DIR) + "/problem_1.yaml"));
  for (const char* key : {"before", "depots", "objective", "speed"}) EXPECT_EQ(plain.find(key), std::string::npos) << key;
}

TEST(MissionExtensions, BadPrecedenceAndWeightsAreRejected) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = kExtended;
    text.replace(text.find(from), from.size(), to);
    return errorOf([&] { parseMission(text, "ext.yaml"); });
  };
  EXPECT_EQ(with("before: [t2]", "before: [t9]"), "ext.yaml: tasks[0].before[0] = 't9': unknown task (not in 'tasks')");
  EXPECT_EQ(with("before: [t2]", "before: [t0]"), "ext.yaml: tasks[0].before[0] = 't0': a task cannot come before itself");
  EXPECT_EQ(with("before: [t2]", "before: [t2, t2]"), "ext.yaml: tasks[0].before[1] = 't2': named twice");
  EXPECT_NE(with("before: [t1]}", "before: [t0]}").find("precedence cycle t0 -> t2 -> t0"), std::string::npos);
  // t2 needs b, t0 and t1 need a: only r0 has both; take b from r0.
  EXPECT_NE(with("capabilities: [a, b], speed: 4", "capabilities: [a], speed: 4").find("no agent has this capability"),
            std::string::npos);
  EXPECT_EQ(with("speed: 4", "speed: 0"), "ext.yaml: agents[0].speed = '0': must be a finite speed > 0 m/s");
  EXPECT_EQ(with("sum: 0.25", "sum: -1"), "ext.yaml: mission.objective.sum = '-1': must be a finite weight >= 0");
  EXPECT_EQ(with("makespan: 1, sum: 0.25", "sum: 0"),
            "ext.yaml: mission.objective = '{makespan: 0, sum: 0}': at least one weight must be > 0");
  EXPECT_EQ(with("depots: [[5, 5], [0, 8]]", "depots: [[5, 5], [0]]"),
            "ext.yaml: depots[1] = '[0]': must be a list [x, y] in metres");
}

TEST(MissionExtensions, ALinkedGroupNeedsOneAgentWithAllItsCapabilities) {
  std::string text = kExtended;
  // r1 gets b too, r0 loses a: t0 (a) and t2 (b) are linked, r1 has both: fine.
  text.replace(text.find("capabilities: [a, b], speed: 4"), 30, "capabilities: [b], speed: 4");
  text.replace(text.find("capabilities: [a]}"), 18, "capabilities: [a, b]}");
  EXPECT_NO_THROW(parseMission(text, "ext.yaml"));
  // Now nobody has both.
  text.replace(text.find("capabilities: [a, b]}"), 21, "capabilities: [a]}");
  EXPECT_EQ(errorOf([&] { parseMission(text, "ext.yaml"); }),
            "ext.yaml: tasks[0].before = 't0, t1, t2': these tasks are linked by precedence, so one agent must do them "
            "all, but no agent has every capability they need (a, b)");
}
