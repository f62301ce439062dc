#pragma once
// The ECTSP benchmark's instance folders (benchmarks/ectsp/README.md, docs/design.md §14) as
// missions: city <ID> -> task city_<ID> (its Precede column -> `before`), salesperson <ID> ->
// agent salesperson_<ID> at its start (its colours, its velocity as `speed`), colour c ->
// capability color_<c>, the destination depots -> `depots`, and the benchmark's objective
// (makespan + 0.1 * sum of the salespersons' times). v_max is the fastest salesperson's velocity.
#include <string>

#include "glocal_core/mission.h"

namespace glocal {

// The three tables of one instance, each as text with the name to report errors against.
struct EctspTables {
  std::string cities, cities_source;
  std::string depots, depots_source;
  std::string salespersons, salespersons_source;
};

// Reads FOLDER/Cities_<k>.txt, Depots_<k>.txt and Salespersons_<k>.txt, k from the folder's
// name `instance_<k>` or else the one Cities_<k>.txt in it. Throws MissionError naming the file,
// the line and the text found there.
Mission loadEctsp(const std::string& folder);
Mission parseEctsp(const EctspTables& tables, const std::string& name);

// True when `path` is a folder holding an ECTSP instance (a Cities_<k>.txt).
bool isEctspFolder(const std::string& path);

}  // namespace glocal
