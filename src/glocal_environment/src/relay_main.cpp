#include "glocal_environment/relay_node.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) { return glocal_ros::runNode<glocal_environment::RelayNode>(argc, argv, "relay"); }
