// caps_summary FILE.h5: a run's diagnostics.h5 at a glance, next to the closed-form theory.
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <numbers>
#include <string>

#include "io/diagnostics_read.hpp"
#include "theory/theory.hpp"

using namespace caps;

namespace {

// Middle of the paper's 0.125 < ε_cr < 0.175.
constexpr double kEpsCritical = 0.15;
constexpr double kDeg = 180.0 / std::numbers::pi;

struct Params {
  const DiagnosticsSeries& d;
  std::string text(const std::string& key) const {
    const auto it = d.attributes.find(key);
    return it == d.attributes.end() ? "?" : it->second;
  }
  double number(const std::string& key) const {
    try {
      return std::stod(text(key));
    } catch (const std::exception&) {
      return std::nan("");
    }
  }
};

// Theory outside its range (h <= 0, unknown law, ...) prints as nan rather than aborting.
double safe(const std::function<double()>& f) {
  try {
    return f();
  } catch (const std::invalid_argument&) {
    return std::nan("");
  }
}

void print_quasi_steady(const QuasiSteadyTable& q, bool drop, double eps, double lambda) {
  std::printf("\nquasi-steady table (%zu rows); V_stresslet (4.17) from S22 = S_mem22 + S_vrat22, %s\n", q.size(),
              drop ? "V_chan_leal (4.6) from the row's D"
                   : "V_corr (4.18) with intercept 0, eps_cr = 0.15");
  std::printf("%8s %11s %11s %9s %8s %9s %5s %12s %12s%s\n", "h", "V_lat", "V_slip", "D",
              "phi[deg]", "T_tt", "conv", "V_stresslet", drop ? "V_chan_leal" : "V_corr",
              drop ? "      D_SH   V_slip_SH" : "");
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double h = q.h[i];
    const double vs =  // + 0.0 prints -0 as 0
        safe([&] { return theory::stresslet_lateral_velocity(q.S_mem[i](1, 1) + q.S_vrat[i](1, 1), h) + 0.0;
        });
    const double vc = safe([&] {
      return drop ? theory::chan_leal_lateral_velocity_from_D(q.D[i], lambda, h)
                  : theory::capsule_lateral_velocity(eps, h, kEpsCritical, 0.0);
    });
    std::printf("%8.4g %11.4e %11.4e %9.5f %8.3f %9.4g %5s %12.4e %12.4e", h, q.v_lat[i],
                q.v_slip[i], q.D[i], q.phi[i] * kDeg, q.tank_treading_period[i],
                q.converged[i] != 0 ? "yes" : "no", vs, vc);
    if (drop)  // Shapira & Haber's deformation (4.5) and slip (4.7) at this height
      std::printf(" %9.5f %11.4e", safe([&] { return theory::shapira_haber_deformation(eps, lambda, h); }),
                  safe([&] { return theory::shapira_haber_slip(lambda, h); }));
    std::printf("\n");
  }
}

int summarize(const std::string& path) {
  const DiagnosticsSeries d = read_diagnostics(path);
  const Params p{d};
  const bool drop = p.text("particle.type") == "drop";
  const bool wall = p.text("flow.wall") == "true";
  const double eps = p.number("particle.capillary"), lambda = p.number("particle.viscosity_ratio");

  std::printf("%s\nsolver %s, version %s\n", path.c_str(), p.text("solver").c_str(),
              p.text("version").c_str());
  std::printf("case: %s, law %s, capillary %s, viscosity_ratio %s, mesh_level %s, wall %s\n",
              p.text("particle.type").c_str(), p.text("particle.law").c_str(),
              p.text("particle.capillary").c_str(), p.text("particle.viscosity_ratio").c_str(),
              p.text("particle.mesh_level").c_str(), p.text("flow.wall").c_str());
  const std::size_t n = d.samples();
  std::printf("samples: %zu\n", n);
  if (n > 0) {
    const std::size_t k = n - 1;
    auto last = [&](const char* name) {
      const auto it = d.series.find(name);
      return it == d.series.end() ? std::nan("") : it->second[k];
    };
    const double v0 = d.series.count("volume") ? d.at("volume").front() : std::nan("");
    const double h = last("yc");
    std::printf("final row: t %.6g  xc %.6g  yc %.6g  D %.5f  phi %.3f deg\n", last("t"),
                last("xc"), h, last("D"), last("phi") * kDeg);
    std::printf("           L %.5f  B %.5f  W %.5f  V_lat %.4e  V_slip %.4e  dV/V0 %.3e\n",
                last("L"), last("B"), last("W"), last("vy"), last("v_slip"),
                (last("volume") - v0) / v0);

    std::printf("\ntheory at the final row%s:\n", wall ? " (h = yc)" : " (unbounded shear)");
    if (wall) {
      const double S22 = d.S_mem[k](1, 1) + d.S_vrat[k](1, 1);
      std::printf("  %-33s V_lat  %.4e  (S22 = %.5g)\n", "stresslet (4.17):",
                  safe([&] { return theory::stresslet_lateral_velocity(S22, h); }), S22);
    }
    if (!drop) {
      const double D = safe([&] {
        return theory::capsule_small_deformation(eps, p.text("particle.law"),
                                                 p.number("particle.C"), p.number("particle.A"));
      });
      std::printf("  %-33s D      %.5f\n", "small deformation (unbounded):", D);
      if (wall)
        std::printf("  %-33s V_lat  %.4e  (eps_cr = %.3g)\n", "correlation (4.18), intercept 0:",
                    safe([&] { return theory::capsule_lateral_velocity(eps, h, kEpsCritical, 0); }),
                    kEpsCritical);
    } else {
      std::printf("  %-33s D_T    %.5f\n", "Taylor (unbounded):",
                  safe([&] { return theory::taylor_deformation(eps, lambda); }));
      if (wall) {
        std::printf("  %-33s D      %.5f\n", "Shapira-Haber (4.5):",
                    safe([&] { return theory::shapira_haber_deformation(eps, lambda, h); }));
        std::printf("  %-33s V_slip %.4e\n", "Shapira-Haber (4.7):",
                    safe([&] { return theory::shapira_haber_slip(lambda, h); }));
        std::printf("  %-33s V_lat  %.4e  (with simulated D: %.4e)\n", "Chan-Leal (4.6):",
                    safe([&] { return theory::chan_leal_lateral_velocity(eps, lambda, h); }),
                    safe([&] {
                      return theory::chan_leal_lateral_velocity_from_D(last("D"), lambda, h);
                    }));
      }
    }
  }
  if (d.quasi_steady) print_quasi_steady(*d.quasi_steady, drop, eps, lambda);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: caps_summary FILE.h5\n");
    return 1;
  }
  try {
    return summarize(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caps_summary: %s\n", e.what());
    return 1;
  }
}
