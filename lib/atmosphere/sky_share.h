// The downwelling sky radiance seen from a sensor above the ground. Along a ray going up
// from the sensor, the radiance at the ground is what the sensor sees, attenuated by the
// layer between them, plus what that layer scatters into the ray:
//   L_sky(0, ω) = τ_below · L_sky(h, ω) + L_below,
// so the sensor sees the share  L_sky(h, ω) / L_sky(0, ω)  of the ground's sky radiance
// that is scattered into the ray above it (1 at the ground, 0 above the atmosphere).
// Atmosphere::skyShareAbove() gives it per channel; the models compute it as follows.
#pragma once

namespace plenoscene {

// The share when the radiance scattered into the ray per unit optical depth is the same
// all along it (a uniform source function J):
//   L_sky(0) = J (1 − T_total),  L_sky(h) = J (1 − T_total / T_below),
//   share    = (1 − T_total / T_below) / (1 − T_total),
// with T_below the transmittance of the ray between the ground and the sensor and T_total
// that from the ground to space. 1 when there is no extinction (and no sky to share).
double uniformSourceSkyShare(double T_below, double T_total);

}  // namespace plenoscene
