#include "glocal_fleet/fleet_sim_node.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) { return glocal_ros::runNode<glocal_fleet::FleetSimNode>(argc, argv, "fleet_sim"); }
