// cov-coordinator: objectives and keyframes of a mission over LCM (CoordinatorNode).
#include <cov/net/NodeMain.h>
#include <cov/objectives/ObjectiveSelector.h>

#include "CoordinatorNode.h"

int main(int argc, char** argv) {
  cov::useSerialImageProcessing();  // Algorithm 1's OpenCV passes on this thread
  return cov::net::runNodeMain<cov::CoordinatorNode>(argc, argv, "cov-coordinator", false);
}
