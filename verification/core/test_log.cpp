// core/log: level filtering, the tag of each level (info untagged), one line per
// message, parse_level's names and its InputError, thread safety (concurrent
// writers never interleave inside a line), and status lines as ordinary lines on
// a sink that is not a terminal.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"

namespace flog = fsi::log;

namespace {
// Restores the default sink and level after each test.
class Log : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = flog::level();
    flog::set_sink(out_);
  }
  void TearDown() override {
    flog::set_sink(std::cerr);
    flog::set_level(saved_);
  }
  std::vector<std::string> lines() const {
    std::vector<std::string> l;
    std::stringstream ss(out_.str());
    std::string s;
    while (std::getline(ss, s)) l.push_back(s);
    return l;
  }
  std::ostringstream out_;
  flog::Level saved_ = flog::Level::info;
};
}  // namespace

TEST_F(Log, LevelsFilterAndTag) {
  flog::set_level(flog::Level::warn);
  flog::debug("d {}", 1);
  flog::info("i {}", 2);
  flog::warn("w {}", 3);
  flog::error("e {}", 4);
  EXPECT_EQ(lines(), (std::vector<std::string>{"warning: w 3", "error: e 4"}));
  flog::set_level(flog::Level::debug);
  flog::info("plain");
  flog::debug("x");
  EXPECT_EQ(lines().at(2), "plain");
  EXPECT_EQ(lines().at(3), "debug: x");
  flog::set_level(flog::Level::off);
  flog::error("never");
  EXPECT_EQ(lines().size(), 4u);
}

TEST_F(Log, StatusIsAnOrdinaryLineOffATerminal) {
  flog::set_level(flog::Level::info);
  flog::status("step 1");
  flog::status("step 2");
  flog::info("done");
  EXPECT_EQ(lines(), (std::vector<std::string>{"step 1", "step 2", "done"}));
  flog::set_level(flog::Level::warn);  // status is info-level
  flog::status("hidden");
  EXPECT_EQ(lines().size(), 3u);
}

TEST_F(Log, ParseLevel) {
  EXPECT_EQ(flog::parse_level("debug"), flog::Level::debug);
  EXPECT_EQ(flog::parse_level("info"), flog::Level::info);
  EXPECT_EQ(flog::parse_level("warn"), flog::Level::warn);
  EXPECT_EQ(flog::parse_level("warning"), flog::Level::warn);
  EXPECT_EQ(flog::parse_level("error"), flog::Level::error);
  EXPECT_EQ(flog::parse_level("off"), flog::Level::off);
  try {
    flog::parse_level("loud");
    ADD_FAILURE() << "accepted";
  } catch (const fsi::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("loud"), std::string::npos) << m;
    EXPECT_NE(m.find("debug, info, warn, error, off"), std::string::npos) << m;
  }
}

TEST_F(Log, ConcurrentWritersNeverInterleaveWithinALine) {
  flog::set_level(flog::Level::info);
  constexpr int kThreads = 4, kEach = 500;
  std::vector<std::thread> t;
  for (int i = 0; i < kThreads; ++i)
    t.emplace_back([i] {
      for (int k = 0; k < kEach; ++k) flog::info("thread {} message {} {}", i, k, std::string(40, 'a' + i));
    });
  for (auto& x : t) x.join();
  const auto l = lines();
  ASSERT_EQ(l.size(), static_cast<std::size_t>(kThreads * kEach));
  std::set<std::string> expected;
  for (int i = 0; i < kThreads; ++i)
    for (int k = 0; k < kEach; ++k)
      expected.insert(fmt::format("thread {} message {} {}", i, k, std::string(40, 'a' + i)));
  EXPECT_EQ(std::set<std::string>(l.begin(), l.end()), expected);
}
