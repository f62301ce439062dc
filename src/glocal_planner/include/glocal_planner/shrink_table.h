#pragma once
// What an agent shrink needs to know about its parent chromosome, worked out once per parent
// (Mutator::fillShrinkTable) and reused for every shrink of it: a good chromosome is the parent of
// many children (on problem_3, each distinct chromosome shrunk is shrunk about 30 times). Per segment,
// whether its tasks could all go elsewhere; per capability, the segments that have it, in order,
// and where each segment stands in that list.
#include <vector>

namespace glocal_planner {

struct ShrinkTable {
  bool valid = false;          // filled for the chromosome it belongs to
  std::vector<char> possible;  // per segment: every task of it has another capable segment
  std::vector<int> count;      // per capability: the segments capable of it
  std::vector<int> list;       // list[c * segments + i]: the i-th segment capable of c
  std::vector<int> position;   // position[c * segments + s]: s's index in list c, or -1
};

}  // namespace glocal_planner
