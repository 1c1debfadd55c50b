// The channel table of cov-analyze, printed before the summaries on the same stream.
#include <cov/analysis/MissionAnalysis.h>
#include <gtest/gtest.h>

#include <sstream>

namespace cov::analysis {
namespace {

TEST(ChannelTable, PrintsOneRowPerChannelAndLeavesTheStreamsFormatAsItWas) {
  ChannelRow row;
  row.channel = "COV_TICK";
  row.type = "tick_t";
  row.messages = 1001;
  row.bytes = 250250;
  row.rateHz = 10.04;
  row.counters.dropped = 2;
  std::ostringstream os;
  printChannelTable(os, {row});
  const std::string table = os.str();
  EXPECT_NE(table.find("COV_TICK"), std::string::npos);
  EXPECT_NE(table.find("   10.0"), std::string::npos);  // the rate, one decimal
  // What the caller prints next keeps the default format: 100, not "1e+02".
  os.str("");
  os << 100.0 << ' ' << 0.125;
  EXPECT_EQ(os.str(), "100 0.125");
}

}  // namespace
}  // namespace cov::analysis
