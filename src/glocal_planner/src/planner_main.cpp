#include "glocal_planner/planner_node.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) { return glocal_ros::runNode<glocal_planner::PlannerNode>(argc, argv, "planner"); }
