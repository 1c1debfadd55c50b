// cov-view: the live view of a running mission (or of lcm-logplayer's replay): the team's
// coverage map rebuilt from the deltas, the agents, their footprints and objectives, in an
// OpenCV window, or as PNG frames at a given rate with --headless.
#include <cov/analysis/AgentList.h>
#include <cov/analysis/MissionAnalysis.h>
#include <cov/net/Clock.h>
#include <cov/net/EventLoop.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/NodeOptions.h>
#include <cov/report/OutputFiles.h>
#include <cov/scenario/Scenario.h>
#include <cov/util/CommandLine.h>

#include <opencv2/imgcodecs.hpp>

#include "MapRenderer.h"
#ifdef COV_VIEW_HAVE_HIGHGUI
#include <opencv2/highgui.hpp>
#endif

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

using cov::net::UsageError;

constexpr const char* kUsage =
    "usage: cov-view --scenario SCENARIO.ini [--lcm-url URL] [--mission ID] [--agents I,J]\n"
    "                [--headless --out DIR] [--rate HZ] [--max-frames N] [--width PX]\n"
    "\n"
    "  --scenario FILE  the mission's scenario (the domain is in no message)\n"
    "  --lcm-url URL    the bus (default: $LCM_DEFAULT_URL, then LCM's default)\n"
    "  --mission ID     the mission to show (default: the first seen)\n"
    "  --key-file FILE  the team's key: only sealed messages are shown (default: $COV_KEY_FILE)\n"
    "  --headless       no window: PNG frames DIR/frame-NNNN.png (needs --out)\n"
    "  --rate HZ        frames per wall second (default 5)\n"
    "  --max-frames N   stop after N frames (default: at the mission's end or Ctrl-C)\n"
    "  --width PX       image width it aims for (default 640)\n";

struct Options {
  std::string scenario, url, mission, out, keyFile;
  std::vector<int> agents;
  bool headless{false};
  double rate{5.0};
  long maxFrames{0};
  int width{640};
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return cov::optionValue(argc, argv, i); };
    if (a == "-h" || a == "--help") throw cov::HelpRequested{};
    if (a == "--scenario")
      o.scenario = value();
    else if (a == "--lcm-url")
      o.url = value();
    else if (a == "--mission")
      o.mission = value();
    else if (a == "--key-file")
      o.keyFile = value();
    else if (a == "--out")
      o.out = value();
    else if (a == "--headless")
      o.headless = true;
    else if (a == "--rate") {
      o.rate = cov::parseNumber(a, value());
      if (!(o.rate > 0.0)) throw UsageError("--rate: must be > 0");
    } else if (a == "--max-frames")
      o.maxFrames = static_cast<long>(cov::parseNumber(a, value()));
    else if (a == "--width")
      o.width = static_cast<int>(cov::parseNumber(a, value()));
    else if (a == "--agents")
      o.agents = cov::analysis::parseAgentList(a, value());
    else
      throw UsageError("unknown argument " + a);
  }
  if (o.scenario.empty()) throw UsageError("--scenario is needed (the domain is in no message)");
  if (o.headless && o.out.empty()) throw UsageError("--headless needs --out DIR");
  return o;
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  bool window = !o.headless;
#ifndef COV_VIEW_HAVE_HIGHGUI
  if (window) throw std::runtime_error("built without OpenCV highgui: use --headless --out DIR");
#endif
  if (window && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw std::runtime_error("no display (DISPLAY is not set): use --headless --out DIR");
  const cov::Scenario scenario = cov::Scenario::load(o.scenario);
  const double target = cov::report::pictureTarget(scenario);
  if (!o.out.empty()) std::filesystem::create_directories(o.out);

  cov::analysis::MissionAnalysis analysis(scenario, o.mission, 5.0,
                                          cov::net::loadTeamKey(o.keyFile));
  cov::view::MapRenderer renderer(target, o.width);
  const std::string url = cov::net::resolveLcmUrl(o.url);
  lcm::LCM bus(url);
  if (!bus.good()) throw std::runtime_error("cannot open LCM at \"" + url + "\"");
  lcm::Subscription* sub = analysis.subscribeAll(bus);
  cov::net::installStopHandlers();
  std::cerr << "cov-view: listening on " << url << (window ? "" : " (headless)")
            << "; Ctrl-C to stop\n";

  const double period = 1.0 / o.rate;
  double next = cov::net::nowSeconds();
  long frames = 0;
  bool last = false;
  while (!cov::net::stopRequested() && !last) {
    cov::net::handleFor(bus, std::max(0.0, std::min(0.02, next - cov::net::nowSeconds())));
    const double now = cov::net::nowSeconds();
    if (now < next) continue;
    next += period;
    if (now - next > 1.0) next = now + period;  // far behind: do not race to catch up
    last = analysis.ended();
    const cv::Mat img = renderer.render(analysis.team(), o.agents);
    if (!o.out.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame-%04ld.png", frames);
      if (!cv::imwrite(o.out + name, img)) throw std::runtime_error("cannot write " + o.out + name);
    }
#ifdef COV_VIEW_HAVE_HIGHGUI
    if (window) {
      cv::imshow("cov-view", img);
      const int key = cv::waitKey(1);
      if (key == 'q' || key == 27) break;
    }
#endif
    ++frames;
    if (o.maxFrames > 0 && frames >= o.maxFrames) break;
  }
  bus.unsubscribe(sub);
  std::cerr << "cov-view: " << frames << " frames, mission \"" << analysis.mission()
            << "\" at t = " << analysis.team().map().time() << (analysis.ended() ? " (ended)" : "")
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cov::runMain("cov-view", kUsage, [&] { return run(argc, argv); });
}
