// An attacker on a keyed team's bus, without the key (tests/lcm/keyed_bus.sh): it hears every
// message and, for every `every`-th one of the team's channels, publishes the same bytes
// again (a replay), the bytes without their last 36 (the seal stripped: unsigned), and the
// bytes with one bit of the encoding flipped (forged); it also publishes, unsealed, a status
// "cov-sim DONE" every 0.2 s. It stops at cov-sim's own (sealed) DONE, or after `seconds`,
// then prints what it sent.
//   cov_lcm_forger URL MISSION EVERY SECONDS
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>
#include <cov/net/TeamKey.h>

#include <cov/status_t.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

namespace {

bool sealed(const std::uint8_t* p, std::size_t size) {
  return size > cov::net::kSealBytes &&
         std::memcmp(p + size - cov::net::kSealBytes, "COV1", 4) == 0;
}

struct Forger {
  lcm::LCM* lcm{nullptr};
  long every{1};
  long seen{0};
  long replayed{0}, unsealed{0}, flipped{0};
  bool simDone{false};
  std::deque<std::string> sent;  // the last messages it published: their echoes are skipped

  void publish(const std::string& channel, const std::string& bytes) {
    lcm->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    sent.push_back(bytes);
    if (sent.size() > 64) sent.pop_front();
  }
  void on(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
    const std::string bytes(static_cast<const char*>(rbuf->data), rbuf->data_size);
    for (const std::string& s : sent)
      if (s == bytes) return;  // its own
    if (channel == cov::net::kStatusChannel && sealed(p, bytes.size())) {
      cov::status_t st;  // LCM's decode ignores the seal after the encoding
      if (st.decode(p, 0, static_cast<int>(bytes.size())) > 0 && st.sender == cov::net::kSimName &&
          st.state == cov::status_t::DONE)
        simDone = true;
    }
    if (channel.rfind("COV_", 0) != 0 || !sealed(p, bytes.size()) || ++seen % every != 0) return;
    publish(channel, bytes);  // the same bytes again
    ++replayed;
    publish(channel, bytes.substr(0, bytes.size() - cov::net::kSealBytes));  // no seal
    ++unsealed;
    std::string flip = bytes;
    flip[flip.size() - cov::net::kSealBytes - 1] ^= 1;  // the encoding's last byte
    publish(channel, flip);
    ++flipped;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: cov_lcm_forger URL MISSION EVERY SECONDS\n");
    return 2;
  }
  lcm::LCM lcm(argv[1]);
  if (!lcm.good()) return 1;
  Forger f;
  f.lcm = &lcm;
  f.every = std::max(1L, std::atol(argv[3]));
  lcm.subscribe(".*", &Forger::on, &f)->setQueueCapacity(1 << 16);
  cov::status_t done{};
  done.mission = argv[2];
  done.sender = cov::net::kSimName;
  done.process = cov::net::kSimName;
  done.agent = -1;
  done.state = cov::status_t::DONE;
  const double end = cov::net::nowSeconds() + std::atof(argv[4]);
  double nextDone = 0.0;
  long dones = 0;
  while (!f.simDone && cov::net::nowSeconds() < end) {
    lcm.handleTimeout(10);
    if (cov::net::nowSeconds() >= nextDone) {
      done.utime = cov::net::nowUtime();
      done.boot = done.utime;
      done.seq = dones++;
      lcm.publish(cov::net::kStatusChannel, &done);
      nextDone = cov::net::nowSeconds() + 0.2;
    }
  }
  std::printf("forger: heard %ld, replayed %ld, unsealed %ld, flipped %ld, forged DONE %ld\n",
              f.seen, f.replayed, f.unsealed, f.flipped, dones);
  return 0;
}
