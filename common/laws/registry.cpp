// The one place that maps a law's case-file name to its class.
#include <cmath>
#include <stdexcept>

#include "laws/evans_skalak.hpp"
#include "laws/law.hpp"
#include "laws/neo_hookean.hpp"
#include "laws/skalak.hpp"

namespace caps {

std::unique_ptr<MembraneLaw> make_law(const LawParameters& p) {
  if (!(p.Gs > 0) || !std::isfinite(p.Gs)) throw std::invalid_argument("shear modulus G_s must be positive");
  if (p.name == "neo-hookean") return std::make_unique<NeoHookean>(p.Gs);
  if (p.name == "skalak") {
    if (!(p.C >= 0)) throw std::invalid_argument("Skalak C must be >= 0");
    return std::make_unique<Skalak>(p.Gs, p.C);
  }
  if (p.name == "evans-skalak") {
    if (!(p.A > 0)) throw std::invalid_argument("Evans-Skalak A must be > 0");
    return std::make_unique<EvansSkalak>(p.Gs, p.A);
  }
  throw std::invalid_argument("unknown membrane law '" + p.name +
                              "' (expected neo-hookean, skalak or evans-skalak)");
}

}  // namespace caps
