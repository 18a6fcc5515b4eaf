#pragma once
// Case-file input shared by the case types that build a dynamic shell (shell_dynamic,
// shell_modal, and the coupled fsi_plunge): the model keys ([mesh], [material],
// [[bc]], [inertia] mass/model) and the HHT-α keys, declared once here and read into
// the solver's objects with the checks and messages of core/case_file.

#include <string>

#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "structure/hht.hpp"
#include "structure/shell_dynamics.hpp"
#include "structure/shell_model.hpp"

namespace fsi::structure {

/// [mesh], [material] (E, nu, thickness, density), [[bc]] and [inertia] mass, model.
void declare_shell_model_keys(CaseSchema& schema);
/// The finalized model of those keys; with `need_support` an empty [[bc]] list is an
/// InputError (a free-flying wing cannot be integrated under a prescribed support).
ShellModel build_shell_model(const CaseFile& c, bool need_support);
/// [inertia] mass and model.
InertiaOptions read_inertia_options(const CaseFile& c);

/// HHT-α keys under `table` (shell_dynamic: "time"; fsi_plunge: "shell"): alpha,
/// rayleigh_mass, rayleigh_stiffness, tolerance, absolute_tolerance, max_iterations,
/// linear_solver.
void declare_hht_keys(CaseSchema& schema, const std::string& table);
/// Those keys; absolute_tolerance defaults to 10 ε E t h √N (h the longest element edge,
/// N the free DOFs), about 25 times the round-off floor of the residual norm.
HhtOptions read_hht_options(const CaseFile& c, const std::string& table, const ShellModel& model);
/// `table`.linear_solver: true for "reuse" (ShellDynamicsOptions::reuse_factorization).
bool read_factor_reuse(const CaseFile& c, const std::string& table);

}  // namespace fsi::structure
