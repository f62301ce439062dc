#include "glocal_clock/clock_node.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) { return glocal_ros::runNode<glocal_clock::ClockNode>(argc, argv, "clock"); }
