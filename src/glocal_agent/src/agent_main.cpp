#include "glocal_agent/agent_node.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) { return glocal_ros::runNode<glocal_agent::AgentNode>(argc, argv, "agent"); }
