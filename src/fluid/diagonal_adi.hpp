#pragma once
// Diagonalised approximate-factorisation ADI (Pulliam & Chaussee 1981, J. Comput. Phys.
// 39:347-363) made consistent with the Weiss-Smith preconditioner (seed eq. 1; Weiss &
// Smith 1995, AIAA J. 33:2050-2057): the cheap alternative to the 5 × 5 block factors
// of adi.hpp, selected with AdiForm::diagonal (AdiSolver::set_form).
//
// The block operator per direction d is D + L_d with D = VΓ_τ/Δτ (+ a₂V/Δt ∂W/∂Q in dual
// time) and L_d the first-order flux-Jacobian differences. Γ and ∂W/∂Q differ only in the
// ∂ρ/∂p of their first column (Θ against ρ_p = 1/(RT)), so the pseudo-time and
// physical-time terms combine exactly into one preconditioning matrix:
//   D = s Γ(U_e),  s = V(1/Δτ + a₂/Δt),  Θ_e = (Θ_τ/Δτ + ρ_p a₂/Δt)/(1/Δτ + a₂/Δt),
// U_e the reference velocity with that Θ (between U_τ and c). Then
//   D + L_d = Γ_e (s + Γ_e⁻¹L_d) ≈ Γ_e T_d (s + δ_d Λ_d) T_d⁻¹,
// with Γ_e⁻¹A_n = T Λ T⁻¹ the eigen-system of preconditioner.hpp at U_e, frozen per cell
// (the Pulliam-Chaussee approximation: T is taken out of the difference operator). The
// factored operator (D + L_i) D⁻¹ (D + L_j) D⁻¹ (D + L_k) ΔQ = −R of adi.hpp becomes
//   ΔQ = T_k (s + δΛ_k)⁻¹ T_k⁻¹ s T_j (s + δΛ_j)⁻¹ T_j⁻¹ s T_i (s + δΛ_i)⁻¹ T_i⁻¹ Γ_e⁻¹ (−R):
// scalar tridiagonal systems along every line, three distinct ones (eigenvalues V, u' ± c')
// for six characteristic unknowns (the temperature wave, the tangential velocity as one
// 3-vector with eigenvalue V, the two acoustic waves).
//
// Upwind splitting of δΛ, cell-centred (Steger-Warming form; Pulliam & Chaussee split
// central differences instead), with each cell's own eigenvalues scaled by its mean face
// area |S̄| in that direction: row m of a wave with eigenvalue λ
//   lower −(λ⁺_{m−1} + σ_{m−1}),  diagonal s_m + |λ_m| + 2σ_m,  upper λ⁻_{m+1} − σ_{m+1},
// λ^± = (λ ± |λ|)/2. This is the block operator of adi.hpp, without its entropy fix, for a
// uniform state with U_e equal to the dissipation's U_r (test_diagonal_adi). The thin-layer
// viscous term diag(0, 4μ/3, 4μ/3, 4μ/3, k)|S|²/V̄ of adi.hpp becomes the scalar
// σ = |S̄|²/V · max(4μ/3, k/c_p)/ρ, the larger of its two diffusivities after Γ⁻¹. Boundary
// and interface neighbours are explicit (ΔQ_ghost = 0).

#include <Eigen/Core>

#include <array>
#include <vector>

#include "fluid/flow_field.hpp"
#include "fluid/gas.hpp"

namespace fsi::fluid {

class Residual;

/// The factors of the AF-ADI operator (AdiSolver::set_form): 5 × 5 block-tridiagonal
/// (adi.hpp) or diagonalised (this header).
enum class AdiForm { block, diagonal };

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// D = V Γ(U_τ)/Δτ + a V ∂W/∂Q = scale · Γ(reference_velocity) (a = a₂/Δt ≥ 0).
struct CombinedPseudoTimeTerm {
  double scale = 0.0;
  double reference_velocity = 0.0;  ///< U_e
};
CombinedPseudoTimeTerm combined_pseudo_time_term(const Vec5& q, double volume, double dtau,
                                                 double time_coefficient, double pseudo_time_ur,
                                                 const IdealGas& gas);

/// Γ(U_r)⁻¹ r in closed form (no matrix): the rows of Γ reduce to
/// [Θ 0 ρ_T; 0 ρI 0; −1 0 ρc_p] (preconditioner.cpp), so δp = U_r²(r₁ − ρ_T e/(ρc_p)).
Vec5 solve_preconditioning_matrix(const Vec5& q, double ur, const IdealGas& gas, const Vec5& r);

/// The eigenvectors of Γ(U_e)⁻¹A_n of one cell along one grid direction.
struct CharacteristicBasis {
  Vec3 normal = Vec3::UnitX();  ///< n̂ of the cell's mean face vector S̄ in that direction
  double density = 1.0;
  double alpha_v = 0.0;  ///< αV, α = (1 − U_e²/c²)/2, V = u·n̂ − w_f
  double c_prime = 1.0;  ///< c' = √(α²V² + U_e²)
};
/// The basis with the eigenvalues and the viscous coefficient of the line operator.
struct CellCharacteristics {
  CharacteristicBasis basis;
  /// |S̄|-scaled eigenvalues V, u' + c', u' − c' (u' = V(1 − α)).
  std::array<double, 3> lambda{};
  double viscous = 0.0;  ///< σ = |S̄|²/V · max(4μ/3, k/c_p)/ρ (0 inviscid)
};
/// `mean_area` S̄, `face_speed` w_f, `volume` > 0 (for σ), `viscous` whether the
/// thin-layer term is included. S̄ = 0 (a collapsed cell) gives zero eigenvalues.
/// Throws NumericalError for an inadmissible q or a non-positive U_e.
CellCharacteristics cell_characteristics(const Vec5& q, const Vec3& mean_area, double face_speed, double ur,
                                         double volume, bool viscous, const IdealGas& gas);

/// w = T⁻¹δQ: (w_T, w_t (3, tangential velocity), w₊, w₋); eigenvalue group of entry e:
/// kCharacteristicGroup[e] (0: V, 1: u' + c', 2: u' − c').
Vec6 to_characteristic(const CharacteristicBasis& c, const Vec5& dq, const IdealGas& gas);
/// δQ = T w, with w_t projected on the tangent plane of n̂ (after a line solve it has
/// picked up its neighbours' normals): from_characteristic(to_characteristic(δQ)) = δQ.
Vec5 from_characteristic(const CharacteristicBasis& c, const Vec6& w, const IdealGas& gas);
inline constexpr std::array<int, 6> kCharacteristicGroup{0, 0, 0, 0, 1, 2};

/// Row m of the three scalar line systems: coefficients per eigenvalue group.
struct ScalarLineRow {
  std::array<double, 3> lower{}, diagonal{}, upper{};
};
/// The rows of one line of n cells from their characteristics and scales s_m.
void assemble_scalar_line(const CellCharacteristics* cells, const double* scales, int n, ScalarLineRow* rows);

/// The diagonalised factors of every block (factor()), applied to residuals (apply()).
class DiagonalAdi {
 public:
  /// One stored row of a factored line: the cell's characteristics (without the
  /// eigenvalues) and the scalar Thomas factors of its three groups.
  struct Row {
    CharacteristicBasis basis;
    std::array<double, 3> lower, inverse_pivot, reduced_upper;
  };
  /// Per cell: what Γ_e⁻¹ and the scale s need.
  struct CellTerm {
    Vec5 q;
    double ur, scale;
  };

  explicit DiagonalAdi(const Residual& residual);

  /// Factors block b at q (U_r and face speeds as the residual has them now), local
  /// pseudo-time steps dt, a₂/Δt = time_coefficient, pseudo-time floor ur_floor
  /// (pseudo_time_reference_velocity). Throws NumericalError for a non-positive pivot
  /// or an inadmissible state (named block, cell).
  void factor(int b, const FlowField& q, const Field& dt, double time_coefficient, double ur_floor);
  /// x = ΔQ of block b for the residual r (real cells; the ghosts of x hold −r).
  void apply(int b, const Field& r, Field& x) const;
  /// factor() and apply() in one pass over the lines, without storing the factors (one
  /// ADI update: 0.43 kB per cell less than factor()). Releases block b's factors of an
  /// earlier factor() (apply() then needs a new factor()).
  void solve(int b, const FlowField& q, const Field& dt, double time_coefficient, double ur_floor,
             const Field& r, Field& x);
  /// Whether every block has been factored.
  bool factored() const;
  void release();

 private:
  struct LineWork {
    std::vector<CellCharacteristics> chars;
    std::vector<double> scales;
    std::vector<ScalarLineRow> line;
    std::vector<Row> rows;  // solve(): the factors of the current line only
    std::vector<Vec6> w;
    explicit LineWork(int n);
  };
  template <class Body>
  void for_each_line(const BlockLayout& lay, int d, Body&& body) const;
  void prepare_cells(int b, const FlowField& q, const Field& dt, double time_coefficient, double ur_floor);
  void factor_line(int b, int d, std::ptrdiff_t c0, LineWork& w, Row* rows) const;
  void solve_line(int b, int d, std::ptrdiff_t c0, const Row* rows, std::vector<Vec6>& w, Field& x) const;
  void start(int b, const Field& r, Field& x) const;

  const Residual& residual_;
  std::vector<std::array<std::vector<Row>, 3>> rows_;  // [block][direction], line-major as adi.cpp
  std::vector<std::vector<CellTerm>> cells_;           // [block][layout slot]
};

}  // namespace fsi::fluid
