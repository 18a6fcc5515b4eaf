// make_free_stream: the non-dimensional free stream must satisfy the physical
// definitions it encodes, each checked from its definition rather than from the
// formula in the code: the equation of state p = ρRT, the Mach number |u|/c with
// c = √(γ p/ρ), the Reynolds number ρ|u|L_ref/μ, the Prandtl number μ c_p/k, the
// dynamic pressure ½ρU² = ½ γ p M², the flow direction for α and β (rotations of
// x towards z and towards y), and a clear InputError for every inadmissible value.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/gas.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;

namespace {
// Every check is a handful of floating-point operations on O(1..1e4) numbers: a few ε_mach.
constexpr double kRoundOff = 1e-14;
}  // namespace

TEST(FlowConditions, FreeStreamSatisfiesTheDefinitions) {
  for (double mach : {0.01, 0.3, 2.5})
    for (double re : {1.0, 3.7e5}) {
      FlowConditions c;
      c.mach = mach;
      c.reynolds = re;
      c.prandtl = 0.71;
      c.gamma = 1.3;
      c.reference_length = 0.25;
      c.angle_of_attack_deg = 7.0;
      c.sideslip_deg = -3.0;
      const FreeStream fs = make_free_stream(c);
      const double rho = density(fs.primitive, fs.gas), speed = fs.velocity.norm();
      double err = 0;
      err =
          std::max(err, std::abs(fs.pressure / (rho * fs.gas.gas_constant * fs.temperature) - 1));  // p = ρRT
      err = std::max(err, std::abs(rho - 1.0) + std::abs(speed - 1.0) + std::abs(fs.temperature - 1.0));
      err = std::max(err, std::abs(speed / std::sqrt(c.gamma * fs.pressure / rho) / mach - 1));  // M
      err = std::max(err, std::abs(mach_number(fs.primitive, fs.gas) / mach - 1));
      err = std::max(err, std::abs(fs.sound_speed * mach - 1));
      err = std::max(err, std::abs(rho * speed * c.reference_length / fs.gas.viscosity / re - 1));  // Re
      err = std::max(err,
                     std::abs(fs.gas.viscosity * fs.gas.cp() / fs.gas.conductivity() / c.prandtl - 1));  // Pr
      err = std::max(err,
                     std::abs(0.5 * rho * speed * speed / (0.5 * c.gamma * fs.pressure * mach * mach) - 1));
      err = std::max(err, (fs.primitive.segment<3>(kU) - fs.velocity).norm());
      EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("free stream M = {}, Re = {}", mach, re),
                                               "max rel. error of the definitions", err, kRoundOff));
    }
}

TEST(FlowConditions, FlowAnglesRotateTowardsZAndY) {
  FlowConditions c;
  c.angle_of_attack_deg = 90.0;
  EXPECT_LT((make_free_stream(c).velocity - fsi::Vec3(0, 0, 1)).norm(), kRoundOff);
  c.angle_of_attack_deg = 0.0;
  c.sideslip_deg = 90.0;
  EXPECT_LT((make_free_stream(c).velocity - fsi::Vec3(0, 1, 0)).norm(), kRoundOff);
  // α = 30°, β = 0: the angle between u∞ and x is 30°, in the x-z plane.
  c.sideslip_deg = 0.0;
  c.angle_of_attack_deg = 30.0;
  const fsi::Vec3 u = make_free_stream(c).velocity;
  EXPECT_NEAR(std::atan2(u.z(), u.x()) * 180 / std::numbers::pi, 30.0, kRoundOff * 100);
  EXPECT_EQ(u.y(), 0.0);
}

TEST(FlowConditions, InfiniteReynoldsIsInviscid) {
  FlowConditions c;
  c.reynolds = std::numeric_limits<double>::infinity();
  const FreeStream fs = make_free_stream(c);
  EXPECT_EQ(fs.gas.viscosity, 0.0);
  EXPECT_EQ(fs.gas.conductivity(), 0.0);
}

TEST(FlowConditions, InadmissibleValuesAreInputErrorsNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Bad {
    const char* field;
    void (*set)(FlowConditions&, double);
    double value;
  };
  const Bad bad[] = {
      {"mach", [](FlowConditions& c, double v) { c.mach = v; }, 0.0},
      {"mach", [](FlowConditions& c, double v) { c.mach = v; }, inf},
      {"reynolds", [](FlowConditions& c, double v) { c.reynolds = v; }, -1.0},
      {"reynolds", [](FlowConditions& c, double v) { c.reynolds = v; }, nan},
      {"prandtl", [](FlowConditions& c, double v) { c.prandtl = v; }, 0.0},
      {"gamma", [](FlowConditions& c, double v) { c.gamma = v; }, 1.0},
      {"reference_length", [](FlowConditions& c, double v) { c.reference_length = v; }, -2.0},
      {"angle_of_attack", [](FlowConditions& c, double v) { c.angle_of_attack_deg = v; }, nan},
      {"sideslip", [](FlowConditions& c, double v) { c.sideslip_deg = v; }, inf},
  };
  for (const auto& b : bad) {
    FlowConditions c;
    b.set(c, b.value);
    try {
      make_free_stream(c);
      ADD_FAILURE() << b.field << " = " << b.value << " accepted";
    } catch (const fsi::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(b.field), std::string::npos) << e.what();
    }
  }
}
