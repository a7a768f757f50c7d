// The world's rule for lapsed liveliness leases (world/lapses.hpp).
#include "world/lapses.hpp"

#include <gtest/gtest.h>

#include <map>

namespace swarm::world {
namespace {

using namespace std::chrono_literals;
using Clock = LapseJudge::Clock;

TEST(LapseJudge, BodyHeardAgainSurvives) {
  LapseJudge judge(1s);
  std::map<std::size_t, std::uint64_t> tokens{{0, 5}, {1, 7}};
  auto heard = [&](std::size_t i) { return tokens[i]; };
  const Clock::time_point t0{};
  judge.lapsed(1, tokens[1], t0);
  EXPECT_TRUE(judge.judge(heard, t0 + 500ms).empty());  // within a lease: still suspect
  EXPECT_TRUE(judge.any_suspect());
  ++tokens[1];  // a token after the lapse
  EXPECT_TRUE(judge.judge(heard, t0 + 900ms).empty());
  EXPECT_FALSE(judge.any_suspect());
  EXPECT_EQ(judge.survived(), 1u);
}

TEST(LapseJudge, SilenceForAFurtherLeaseIsDeath) {
  LapseJudge judge(1s);
  std::map<std::size_t, std::uint64_t> tokens{{0, 5}, {2, 9}};
  auto heard = [&](std::size_t i) { return tokens[i]; };
  const Clock::time_point t0{};
  judge.lapsed(2, 9, t0);
  judge.lapsed(0, 5, t0 + 200ms);
  judge.lapsed(2, 9, t0 + 800ms);  // lapsed again: the first lapse's time counts
  EXPECT_TRUE(judge.judge(heard, t0 + 1s).empty());
  EXPECT_EQ(judge.judge(heard, t0 + 1100ms), std::vector<std::size_t>{2});
  ++tokens[0];
  EXPECT_TRUE(judge.judge(heard, t0 + 1300ms).empty());  // body 0 was heard from in time
  EXPECT_EQ(judge.survived(), 1u);
  EXPECT_FALSE(judge.any_suspect());
  EXPECT_EQ(judge.take_cleared(), std::vector<std::size_t>{0});  // the timeline's lapse survived
  EXPECT_TRUE(judge.take_cleared().empty());                     // once
}

TEST(LapseJudge, ALapseIsNewOnlyForABodyNotYetSuspect) {
  LapseJudge judge(1s);
  const Clock::time_point t0{};
  EXPECT_TRUE(judge.lapsed(4, 1, t0));
  EXPECT_FALSE(judge.lapsed(4, 1, t0 + 100ms));  // the timeline shows one lapse, not two
}

TEST(LapseJudge, TokenCountedBeforeTheLapseDoesNotClearIt) {
  LapseJudge judge(1s);
  judge.lapsed(4, 12, Clock::time_point{});  // 12 tokens, the last before the lease ran out
  auto heard = [](std::size_t) { return std::uint64_t{12}; };
  EXPECT_EQ(judge.judge(heard, Clock::time_point{} + 2s), std::vector<std::size_t>{4});
  EXPECT_EQ(judge.survived(), 0u);
}

}  // namespace
}  // namespace swarm::world
