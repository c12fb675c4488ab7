#pragma once
// Neo-Hookean membrane (2.3)–(2.4): a thin sheet of incompressible rubber; strain softening.
#include "laws/law.hpp"

namespace caps {

class NeoHookean final : public MembraneLaw {
 public:
  using MembraneLaw::MembraneLaw;
  std::string name() const override { return "neo-hookean"; }
  double energy(double l1, double l2) const override {
    return 0.5 * Gs_ * (l1 * l1 + l2 * l2 + 1.0 / (l1 * l1 * l2 * l2));
  }
  Tensions tensions(double l1, double l2) const override {
    const double J = l1 * l2, inv = 1.0 / (J * J);
    return {Gs_ / J * (l1 * l1 - inv), Gs_ / J * (l2 * l2 - inv)};
  }
};

}  // namespace caps
