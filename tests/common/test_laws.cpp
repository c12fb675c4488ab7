// Membrane laws: tensions are the energy's derivatives, small-strain agreement, uniaxial stretch.
#include <gtest/gtest.h>

#include <cmath>

#include "laws/law.hpp"

using namespace caps;

namespace {
std::vector<LawParameters> all_laws(double Gs = 1.7) {
  return {{"neo-hookean", Gs, 1.0, 3.0}, {"skalak", Gs, 1.0, 3.0}, {"skalak", Gs, 10.0, 3.0},
          {"evans-skalak", Gs, 1.0, 3.0}, {"evans-skalak", Gs, 1.0, 50.0}};
}
}  // namespace

TEST(Laws, TensionsAreEnergyDerivatives) {
  // τ₁ = (1/λ₂) ∂W/∂λ₁, τ₂ = (1/λ₁) ∂W/∂λ₂; central differences, error O(h²) ~ 1e-10.
  const double h = 1e-5;
  for (const auto& p : all_laws()) {
    const auto law = make_law(p);
    for (double l1 : {0.7, 1.0, 1.3, 2.1})
      for (double l2 : {0.8, 1.0, 1.15, 1.6}) {
        const double dW1 = (law->energy(l1 + h, l2) - law->energy(l1 - h, l2)) / (2 * h);
        const double dW2 = (law->energy(l1, l2 + h) - law->energy(l1, l2 - h)) / (2 * h);
        const Tensions t = law->tensions(l1, l2);
        const double scale = 1.0 + std::abs(dW1) + std::abs(dW2);
        EXPECT_NEAR(t.t1, dW1 / l2, 1e-7 * scale) << law->name() << " " << l1 << " " << l2;
        EXPECT_NEAR(t.t2, dW2 / l1, 1e-7 * scale) << law->name() << " " << l1 << " " << l2;
      }
  }
}

TEST(Laws, ZeroTensionInReferenceState) {
  for (const auto& p : all_laws()) {
    const Tensions t = make_law(p)->tensions(1.0, 1.0);
    EXPECT_NEAR(t.t1, 0.0, 1e-14);
    EXPECT_NEAR(t.t2, 0.0, 1e-14);
  }
}

TEST(Laws, AgreeToFirstOrderAtC1A3) {
  // λ = 1 + e: τ₁ ≈ G_s(4e₁ + 2e₂) for NH, SK (C = 1) and ES (A = 3); the remainder is O(e²).
  const double Gs = 2.0;
  for (const char* name : {"neo-hookean", "skalak", "evans-skalak"}) {
    const auto law = make_law({name, Gs, 1.0, 3.0});
    for (double e : {1e-3, 1e-4}) {
      const double e1 = e, e2 = -0.4 * e;
      const Tensions t = law->tensions(1 + e1, 1 + e2);
      EXPECT_NEAR(t.t1, Gs * (4 * e1 + 2 * e2), 20 * Gs * e * e) << name;
      EXPECT_NEAR(t.t2, Gs * (4 * e2 + 2 * e1), 20 * Gs * e * e) << name;
    }
  }
}

TEST(Laws, UniaxialStretchOfFlatMembraneNeoHookean) {
  // Uniaxial tension (τ₂ = 0): NH gives λ₂² = 1/(λ₁²λ₂²) ⇒ λ₂ = λ₁^(−1/2), and then
  // τ₁ = G_s(λ₁² − 1/λ₁)/√λ₁ in closed form.
  const double Gs = 1.0;
  const auto law = make_law({"neo-hookean", Gs, 1.0, 3.0});
  for (double l1 : {1.1, 1.5, 2.0, 3.0}) {
    const double l2 = 1.0 / std::sqrt(l1);
    const Tensions t = law->tensions(l1, l2);
    EXPECT_NEAR(t.t2, 0.0, 1e-13);
    EXPECT_NEAR(t.t1, Gs * (l1 * l1 - 1.0 / l1) / std::sqrt(l1), 1e-13);
  }
}

TEST(Laws, UniaxialStretchSkalakAndEvansSkalak) {
  // Solve τ₂(λ₁, λ₂) = 0 for the lateral stretch λ₂ by bisection; with τ₂ = 0 the axial
  // tension is the law's shear part alone, τ₁ = τ₁ − τ₂, whose closed form has no area term:
  // ES: G_s(λ₁² − λ₂²)/J²;  SK: (G_s/J)[λ₁²(λ₁² − 1) − λ₂²(λ₂² − 1)].
  for (const char* name : {"skalak", "evans-skalak"}) {
    const auto law = make_law({name, 1.0, 1.0, 3.0});
    for (double l1 : {1.2, 1.8}) {
      double lo = 0.2, hi = 1.0;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (law->tensions(l1, mid).t2 > 0 ? hi : lo) = mid;
      }
      const double l2 = 0.5 * (lo + hi), J = l1 * l2;
      const double t1 = law->tensions(l1, l2).t1;
      // τ₁ − τ₂ is the law's shear part, independent of the area part: check it exactly.
      if (std::string(name) == "evans-skalak") {
        EXPECT_NEAR(t1, (l1 * l1 - l2 * l2) / (J * J), 1e-10);
      } else {
        EXPECT_NEAR(t1, (l1 * l1 * (l1 * l1 - 1) - l2 * l2 * (l2 * l2 - 1)) / J, 1e-10);
      }
      EXPECT_GT(t1, 0.0);
      EXPECT_LT(l2, 1.0);  // lateral contraction
    }
  }
}

TEST(Laws, RejectsUnknownAndImpossible) {
  EXPECT_THROW(make_law({"mooney", 1.0, 1.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(make_law({"neo-hookean", -1.0, 1.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(make_law({"skalak", 1.0, -1.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(make_law({"evans-skalak", 1.0, 1.0, 0.0}), std::invalid_argument);
}
