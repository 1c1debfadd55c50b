// cov-agent --id I: one robot of a mission over LCM (AgentNode).
#include "AgentNode.h"

#include <cov/net/NodeMain.h>

int main(int argc, char** argv) {
  return cov::net::runNodeMain<cov::AgentNode>(argc, argv, "cov-agent", true);
}
