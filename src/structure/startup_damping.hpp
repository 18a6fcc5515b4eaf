#pragma once
// Start-up damping: an added mass-proportional Rayleigh damping a0(t) M that is held for
// a while and then removed smoothly, so that the start-up transient of a lightly damped
// forced structure (the free response of its wet first mode, excited by a start from
// rest) dies in a few forcing periods instead of tens, while the periodic state that
// follows is the undamped one (a0 = 0 once the schedule ends).
//
// Not part of the seed (Cho et al. 2019 start from rest and run until periodic). It is
// the structural analogue of the ramps that shorten start-up transients in periodic
// forced-response computations; what it leaves behind is measured, not assumed: the
// periods after the schedule must be judged periodic like any other (fsi_periods.py).
//
//   a0(t) = 4π ζ_a f_ref · s(t),
//   s = 1 (t ≤ t_h),  ½(1 + cos(π (t − t_h)/t_r)) (t_h < t < t_h + t_r),  0 after
//
// Mass-proportional damping gives mode i the ratio a0/(2ω_i) (Clough & Penzien, Dynamics
// of Structures, 2nd ed. 1993, §12-5), so the mode at f_ref gets ζ_a and a mode at f gets
// ζ_a f_ref/f. With a fluid the damping acts on the structural mass M_s alone while the
// wet mode also moves the added mass M_a, so the wet mode at f_ref gets only
// ζ_a M_s/(M_s + M_a) = ζ_a (f_wet/f_dry)² (the stiffness being the same wet and dry):
// for the highly flexible Heathcote wing (4.85 Hz dry, ~2.5 Hz wet) about ζ_a/4.
// The cosine removal has a continuous a0 and da0/dt at both ends. Removing
// the damping re-excites a small free response, the less the slower the removal: in a
// single-mode model base-excited at r = f/f₁ = 1.8 with ζ = 0.04 (the highly flexible
// wing at kG 4.8), ζ_a = 0.3 at f₁ held one period and removed over six leaves ~1 % of
// the start from rest's free response at the end, against 38 % from rest after the same
// seven periods (verification/structure/test_startup_damping.cpp measures it).

namespace fsi::structure {

struct StartupDamping {
  double ratio = 0.0;         ///< ζ_a at the reference frequency (0: none)
  double frequency_hz = 0.0;  ///< f_ref [Hz], > 0 when ratio > 0
  double hold = 0.0;          ///< t_h [s]: full damping until then
  double ramp = 0.0;          ///< t_r [s]: the removal's duration

  /// InputError for a negative or non-finite ratio, times or frequency, or a
  /// frequency ≤ 0 with a ratio > 0.
  void validate() const;
  bool active() const { return ratio > 0.0; }
  /// t_h + t_r: a0 = 0 from then on.
  double end_time() const { return hold + ramp; }
  /// s(t) ∈ [0, 1] above (1 before t = 0).
  double factor(double t) const;
  /// a0(t) = 4π ζ_a f_ref s(t) [1/s].
  double mass_coefficient(double t) const;
};

}  // namespace fsi::structure
