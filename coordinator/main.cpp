// cov-coordinator: objectives and keyframes of a mission over LCM (CoordinatorNode).
#include <cov/net/NodeMain.h>

#include "CoordinatorNode.h"

int main(int argc, char** argv) {
  return cov::net::runNodeMain<cov::CoordinatorNode>(argc, argv, "cov-coordinator", false);
}
