// The `main` of cov-sim, cov-agent and cov-coordinator: parse, load, open LCM, loop, report.
#pragma once

#include <cov/net/EventLoop.h>
#include <cov/net/NodeOptions.h>
#include <cov/scenario/Scenario.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

namespace cov::net {

/// Runs one node until its mission ends or SIGINT/SIGTERM. @return the process exit code:
/// 0 when done or stopped on request, 1 on an error, 2 on a usage error.
template <class Node>
int runNodeMain(int argc, char** argv, const char* program, bool needsId) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << "usage: " << program << " SCENARIO.ini" << (needsId ? " --id I" : "")
                << " [options]\n\n"
                << nodeOptionsHelp() << "\n"
                << scenarioStrategiesHelp();
      return 0;
    }
  return runMain(program, "", [&] {
    const NodeOptions o = parseNodeOptions(argc, argv, needsId);
    const Scenario scenario = Scenario::load(o.scenarioPath, o.overrides);
    lcm::LCM lcm(o.url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at \"" + o.url + "\"");
    installStopHandlers();
    Node node(lcm, scenario, o);
    while (!node.done() && !stopRequested()) {
      handleFor(lcm, node.idleFor());
      node.poll();
    }
    node.finish(!node.done());
    return 0;
  });
}

}  // namespace cov::net
