// cov-agent --id I: one robot of a mission over LCM (AgentNode).
#include <cov/net/NodeMain.h>
#include <cov/objectives/ObjectiveSelector.h>

#include "AgentNode.h"

int main(int argc, char** argv) {
  cov::useSerialImageProcessing();  // its own Algorithm 1 runs on this thread (AgentNode)
  return cov::net::runNodeMain<cov::AgentNode>(argc, argv, "cov-agent", true);
}
