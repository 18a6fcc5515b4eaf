// The timing wrapper of a participant (timed_participant.hpp): it forwards input,
// output and commit unchanged, counts calls, and its clock measures at least the time
// the wrapped solve() is known to take (a sleep of 10 ms: sleep_for guarantees at least
// that; no upper bound is asserted — timings are not test criteria), also when it throws.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "coupling/timed_participant.hpp"

using namespace fsi;
using namespace fsi::coupling;

namespace {

class Slow final : public CouplingParticipant {
 public:
  VecX solve(const VecX& x) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (fail) throw std::runtime_error("solver failed");
    return 2.0 * x;
  }
  void commit() override { ++commits; }
  bool fail = false;
  int commits = 0;
};

}  // namespace

TEST(TimedParticipant, ForwardsAndMeasuresAtLeastTheSleep) {
  Slow slow;
  TimedParticipant timed(slow);
  const VecX x = VecX::LinSpaced(6, 1.0, 6.0);
  EXPECT_EQ(timed.solve(x), 2.0 * x);
  timed.commit();
  EXPECT_EQ(slow.commits, 1);
  EXPECT_EQ(timed.calls(), 1);
  EXPECT_GE(timed.seconds(), 0.010);
  slow.fail = true;
  EXPECT_THROW(timed.solve(x), std::runtime_error);
  EXPECT_EQ(timed.calls(), 2);
  EXPECT_GE(timed.seconds(), 0.020);  // the failed call's time counts too
  timed.reset();
  EXPECT_EQ(timed.calls(), 0);
  EXPECT_EQ(timed.seconds(), 0.0);
}
