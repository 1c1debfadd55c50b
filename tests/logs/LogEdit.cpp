// cov_log_edit: the damaged and filtered logs of the log tests, made with lcm::LogFile.
//   cov_log_edit copy IN OUT [--only CH1,CH2] [--foreign-every N] [--drop CH --drop-every N]
//       the events of IN (only those channels), a foreign event (channel OTHER_ROBOT, 12
//       bytes) after every N-th; without the N-th, 2N-th, ... event of channel CH
//   cov_log_edit corrupt FILE CHANNEL N
//       in place: flips the first byte (the fingerprint) of the N-th event (1-based) of CHANNEL
//   cov_log_edit length FILE CHANNEL N VALUE
//       in place: writes VALUE (int32) as the data length of the N-th event of CHANNEL
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <set>
#include <sstream>
#include <string>

namespace {

int copy(int argc, char** argv) {
  std::set<std::string> only;
  long foreignEvery = 0, dropEvery = 0, seenDrop = 0;
  std::string drop;
  for (int i = 4; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--only") == 0) {
      std::stringstream ss(argv[i + 1]);
      std::string c;
      while (std::getline(ss, c, ',')) only.insert(c);
    } else if (std::strcmp(argv[i], "--foreign-every") == 0) {
      foreignEvery = std::atol(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--drop") == 0) {
      drop = argv[i + 1];
    } else if (std::strcmp(argv[i], "--drop-every") == 0) {
      dropEvery = std::atol(argv[i + 1]);
    }
  }
  lcm::LogFile in(argv[2], "r"), out(argv[3], "w");
  if (!in.good() || !out.good()) return 1;
  long n = 0;
  char foreign[12] = "not-ours...";
  while (const lcm::LogEvent* e = in.readNextEvent()) {
    if (!only.empty() && only.count(e->channel) == 0) continue;
    if (dropEvery > 0 && e->channel == drop && ++seenDrop % dropEvery == 0) continue;
    lcm::LogEvent copy = *e;
    if (out.writeEvent(&copy) != 0) return 1;
    if (foreignEvery > 0 && ++n % foreignEvery == 0) {
      lcm::LogEvent f;
      f.eventnum = 0;
      f.timestamp = e->timestamp;
      f.channel = "OTHER_ROBOT";
      f.datalen = sizeof foreign;
      f.data = foreign;
      if (out.writeEvent(&f) != 0) return 1;
    }
  }
  return 0;
}

// The offset of the N-th event of `channel` in `file` (its data, or with `lengthField` its
// data length's 4 bytes), or -1.
long eventOffset(const char* file, const std::string& channel, long nth, bool lengthField) {
  lcm::LogFile in(file, "r");
  if (!in.good()) return -1;
  long seen = 0;
  while (const lcm::LogEvent* e = in.readNextEvent()) {
    if (e->channel == channel && ++seen == nth) {
      const long data = std::ftell(in.getFilePtr()) - e->datalen;
      return lengthField ? data - static_cast<long>(e->channel.size()) - 4 : data;
    }
  }
  std::cerr << "cov_log_edit: no event " << nth << " on " << channel << "\n";
  return -1;
}

int corrupt(char** argv) {
  const long offset = eventOffset(argv[2], argv[3], std::atol(argv[4]), false);
  if (offset < 0) return 1;
  std::FILE* f = std::fopen(argv[2], "r+b");
  if (!f || std::fseek(f, offset, SEEK_SET) != 0) return 1;
  const int c = std::fgetc(f);
  std::fseek(f, offset, SEEK_SET);
  std::fputc(c ^ 0xff, f);
  std::fclose(f);
  std::cout << "corrupted byte " << offset << "\n";
  return 0;
}

int length(char** argv) {
  const long offset = eventOffset(argv[2], argv[3], std::atol(argv[4]), true);
  if (offset < 0) return 1;
  const auto v = static_cast<std::uint32_t>(std::atol(argv[5]));
  const unsigned char b[4] = {static_cast<unsigned char>(v >> 24),
                              static_cast<unsigned char>(v >> 16),
                              static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
  std::FILE* f = std::fopen(argv[2], "r+b");
  if (!f || std::fseek(f, offset, SEEK_SET) != 0 || std::fwrite(b, 1, 4, f) != 4) return 1;
  std::fclose(f);
  std::cout << "data length at byte " << offset << " set to " << v << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::strcmp(argv[1], "copy") == 0) return copy(argc, argv);
  if (argc == 5 && std::strcmp(argv[1], "corrupt") == 0) return corrupt(argv);
  if (argc == 6 && std::strcmp(argv[1], "length") == 0) return length(argv);
  std::cerr << "usage: cov_log_edit copy IN OUT [--only CH,...] [--foreign-every N] "
               "[--drop CH --drop-every N] | "
               "corrupt FILE CHANNEL N | length FILE CHANNEL N VALUE\n";
  return 2;
}
