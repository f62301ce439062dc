#include "glocal_environment/environment_node.h"
#include "glocal_environment/environment_node_journal.h"
#include "glocal_ros/node_main.h"

int main(int argc, char** argv) {
  return glocal_ros::runNode<glocal_environment::EnvironmentNode>(argc, argv, "environment",
                                                                  &glocal_environment::announceStartFailure);
}
