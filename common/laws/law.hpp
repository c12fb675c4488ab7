#pragma once
// Interface of a hyperelastic membrane law, written in the principal stretches λ₁, λ₂ as in
// the paper's (2.3)–(2.8). W is per unit undeformed area; the principal Cauchy tensions
// (per unit deformed length) are τ₁ = (1/λ₂) ∂W/∂λ₁ and τ₂ = (1/λ₁) ∂W/∂λ₂.
// A new law is one small file: derive from MembraneLaw and register it in laws/registry.cpp.
#include <memory>
#include <string>
#include <utility>

namespace caps {

struct Tensions {
  double t1, t2;
};

class MembraneLaw {
 public:
  explicit MembraneLaw(double Gs) : Gs_(Gs) {}
  virtual ~MembraneLaw() = default;
  virtual std::string name() const = 0;
  virtual double energy(double l1, double l2) const = 0;      // W(λ₁, λ₂)
  virtual Tensions tensions(double l1, double l2) const = 0;  // τ₁, τ₂
  double shear_modulus() const { return Gs_; }

 protected:
  double Gs_;  // G_s = 1/ε in code units
};

struct LawParameters {
  std::string name = "neo-hookean";  // "neo-hookean" | "skalak" | "evans-skalak"
  double Gs = 1.0;
  double C = 1.0;  // Skalak area parameter
  double A = 3.0;  // Evans–Skalak area parameter (K_s = A G_s)
};

// Throws std::invalid_argument for an unknown name or impossible parameter.
std::unique_ptr<MembraneLaw> make_law(const LawParameters& p);

}  // namespace caps
