// cov-sim: the world of a mission over LCM (SimNode).
#include <cov/net/NodeMain.h>

#include "SimNode.h"

int main(int argc, char** argv) {
  return cov::net::runNodeMain<cov::SimNode>(argc, argv, "cov-sim", false);
}
