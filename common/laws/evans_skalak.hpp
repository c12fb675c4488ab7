#pragma once
// Evans & Skalak (1979) membrane: shear and dilation added independently, K_s = A G_s.
// The energy is the one whose derivatives give the paper's tensions (2.8); the printed (2.7)
// is garbled (λ₁λ₁ for λ₁λ₂ and A for A/2), see the physics notes.
#include "laws/law.hpp"

namespace caps {

class EvansSkalak final : public MembraneLaw {
 public:
  EvansSkalak(double Gs, double A) : MembraneLaw(Gs), A_(A) {}
  std::string name() const override { return "evans-skalak"; }
  double energy(double l1, double l2) const override {
    const double J = l1 * l2;
    return Gs_ * ((l1 * l1 + l2 * l2) / (2.0 * J) - 1.0 + 0.5 * A_ * (J - 1.0) * (J - 1.0));
  }
  Tensions tensions(double l1, double l2) const override {
    const double J = l1 * l2, shear = (l1 * l1 - l2 * l2) / (2.0 * J * J), area = A_ * (J - 1.0);
    return {Gs_ * (shear + area), Gs_ * (-shear + area)};
  }
  double A() const { return A_; }

 private:
  double A_;
};

}  // namespace caps
