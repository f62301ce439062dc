#include "glocal_viz/viz_node.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) { return glocal_ros::runNode<glocal_viz::VizNode>(argc, argv, "viz"); }
