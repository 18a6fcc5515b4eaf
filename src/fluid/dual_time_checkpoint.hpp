#pragma once
// The committed dual-time state (Q^n, Q^{n−1} with their ghost cells, the real nodes at
// n and n−1, step and time: DualTimeState) as records of an io/checkpoint file, shared
// by the fluid_unsteady and fsi_plunge checkpoints. Record names and order are part of
// those files' format.

#include "fluid/dual_time.hpp"
#include "fluid/flow_conditions.hpp"
#include "io/checkpoint.hpp"

namespace fsi::fluid {

void put_dual_time_state(io::CheckpointWriter& w, const DualTimeState& state);
/// Reads what put_dual_time_state wrote for this grid; CheckpointError (corrupt) naming
/// the record for a count or size that does not fit the grid.
DualTimeState get_dual_time_state(io::CheckpointReader& r, const MultiblockGrid& grid, const FreeStream& fs);

/// A restart refused as another case's (`refused`, CheckpointError other_case) of a
/// newton_krylov run with single-precision ADI factors: when the checkpoint's header
/// matches `fingerprint_with_double_factors` (the same settings with
/// preconditioner_single_precision = false, the default before 2026-12-25), throws
/// CheckpointError (other_case) saying to set that key to false to continue it;
/// otherwise rethrows `refused`.
[[noreturn]] void explain_factor_precision_mismatch(const io::CheckpointError& refused,
                                                    const std::filesystem::path& file,
                                                    std::string_view case_type,
                                                    std::uint64_t fingerprint_with_double_factors);

}  // namespace fsi::fluid
