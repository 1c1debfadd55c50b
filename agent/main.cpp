// cov-agent --id I: one robot of a mission over LCM (AgentNode).
#include <cov/net/NodeMain.h>

#include "AgentNode.h"

int main(int argc, char** argv) {
  return cov::net::runNodeMain<cov::AgentNode>(argc, argv, "cov-agent", true);
}
