#include "coupling/timed_participant.hpp"

namespace fsi::coupling {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

VecX TimedParticipant::solve(const VecX& input) {
  const auto t0 = std::chrono::steady_clock::now();
  // Timed also when solve() throws: the time was spent.
  struct Add {
    double& s;
    std::chrono::steady_clock::time_point t0;
    ~Add() { s += seconds_since(t0); }
  } add{seconds_, t0};
  ++calls_;
  return inner_.solve(input);
}

void TimedParticipant::commit() {
  const auto t0 = std::chrono::steady_clock::now();
  inner_.commit();
  seconds_ += seconds_since(t0);
}

}  // namespace fsi::coupling
