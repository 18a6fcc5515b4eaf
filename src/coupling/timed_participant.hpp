#pragma once
// A participant that measures the wall time of the one it wraps (solve() and
// commit()), for the coupled case's "where does the time go" report (issue 12's
// performance table: fluid, shell, mapping, deformation, coupling). Wall time of the
// calling thread's view (steady clock), so OpenMP work inside counts once.

#include "core/stopwatch.hpp"
#include "core/types.hpp"
#include "coupling/coupled_step.hpp"

namespace fsi::coupling {

class TimedParticipant final : public CouplingParticipant {
 public:
  /// `inner` must outlive the wrapper.
  explicit TimedParticipant(CouplingParticipant& inner) : inner_(inner) {}
  VecX solve(const VecX& input) override;
  void commit() override;
  /// Seconds spent in solve() and commit() since the last reset().
  double seconds() const { return seconds_; }
  int calls() const { return calls_; }
  void reset() {
    seconds_ = 0.0;
    calls_ = 0;
  }

 private:
  CouplingParticipant& inner_;
  double seconds_ = 0.0;
  int calls_ = 0;
};

using fsi::seconds_since;  // core/stopwatch.hpp (plunge_case.cpp's step times)

}  // namespace fsi::coupling
