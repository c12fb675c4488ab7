#pragma once
// (4.17) at finite size: the wall's image flow of the capsule's stresslet, averaged over the
// capsule's volume instead of taken at its centre.
//
// The centroid moves with the mean velocity of the fluid inside the membrane (ẋ_c = (1/V)∫_V u dV
// for the material volume), so the share of the wall's image system in V_lat is the mean of its
// flow over the capsule; (4.17) is the first term of that mean's Taylor series about the centre
// (the next, O((a/h)²) relative, is the Faxén-type term (a²/10)∇²u of a sphere). The source is the
// point stresslet S at the centroid (theory::blake_stresslet_velocity, image part), the volume the
// equivalent ellipsoid of the shape: semi-axes L, B (shear plane, L inclined at φ to the flow)
// and W (vorticity axis), from (4.2)–(4.4).
#include "types.hpp"

namespace caps::analysis {

struct FiniteSizeDrift {
  double centre;  // the image flow's V_lat at the centroid: (4.17), −(9/(64π)) S₂₂/h²
  double volume;  // its mean over the equivalent ellipsoid
};

// S in units of μγ̇a³ (S_mem + S_vrat), lengths in a; velocities in γ̇a. n: Gauss points in r
// and cos θ (2n in the azimuth).
FiniteSizeDrift image_drift_over_volume(const Mat3& S, double h, double L, double B, double W,
                                        double phi, int n = 12);

}  // namespace caps::analysis
