#pragma once
// Skalak et al. (1973) membrane (2.5)–(2.6): strain hardening; C penalises area change
// (small-strain area modulus K_s = G_s(1 + 2C)).
#include "laws/law.hpp"

namespace caps {

class Skalak final : public MembraneLaw {
 public:
  Skalak(double Gs, double C) : MembraneLaw(Gs), C_(C) {}
  std::string name() const override { return "skalak"; }
  double energy(double l1, double l2) const override {
    const double a = l1 * l1, b = l2 * l2, j2 = a * b - 1.0;
    return 0.25 * Gs_ * ((a * a + b * b - 2 * a - 2 * b + 2) + C_ * j2 * j2);
  }
  Tensions tensions(double l1, double l2) const override {
    const double a = l1 * l1, b = l2 * l2, J = l1 * l2, area = C_ * a * b * (a * b - 1.0);
    return {Gs_ / J * (a * (a - 1.0) + area), Gs_ / J * (b * (b - 1.0) + area)};
  }
  double C() const { return C_; }

 private:
  double C_;
};

}  // namespace caps
