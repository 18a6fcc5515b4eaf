#include "coupling/timed_participant.hpp"

namespace fsi::coupling {

VecX TimedParticipant::solve(const VecX& input) {
  const ScopedSeconds timer(seconds_);  // also when solve() throws: the time was spent
  ++calls_;
  return inner_.solve(input);
}

void TimedParticipant::commit() {
  const ScopedSeconds timer(seconds_);
  inner_.commit();
}

}  // namespace fsi::coupling
