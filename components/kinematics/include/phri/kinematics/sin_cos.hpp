// sin and cos of a few angles at once (the joint angles of forward kinematics): Cephes' reduction
// by pi/4 in three parts and its degree-13/14 polynomials, as a branch-free loop that the compiler
// vectorises (libm's sincos is one call per angle). Within 2 ulp of std::sin and std::cos for
// |x| <= 1e6 rad (SinCos.* in the kinematics tests); outside that, or not finite, it calls them.
#pragma once

#include <cmath>
#include <cstdint>

namespace phri::kin {

inline void sinCos(const double* x, double* s, double* c, int n) {
  constexpr double kFourOverPi = 1.27323954473516268615, kDp1 = 7.85398125648498535156e-1,
                   kDp2 = 3.77489470793079817668e-8, kDp3 = 2.69515142907905952645e-15;
  bool all_small = true;
  for (int i = 0; i < n; ++i) {
    const double ax = std::abs(x[i]);
    all_small &= ax <= 1e6;
    const double a = ax <= 1e6 ? ax : 0.0;  // the others below, by libm
    std::int32_t j = static_cast<std::int32_t>(a * kFourOverPi);
    j += j & 1;  // to an even multiple of pi/4: z in [-pi/4, pi/4]
    const double y = static_cast<double>(j);
    const double z = ((a - y * kDp1) - y * kDp2) - y * kDp3, zz = z * z;
    const double ps = z + z * zz * (((((1.58962301576546568060e-10 * zz - 2.50507477628578072866e-8) * zz +
                                       2.75573136213857245213e-6) * zz - 1.98412698295895385996e-4) * zz +
                                     8.33333333332211858878e-3) * zz - 1.66666666666666307295e-1);
    const double pc = 1.0 - 0.5 * zz + zz * zz * (((((-1.13585365213876817300e-11 * zz + 2.08757008419747316778e-9) * zz -
                                                     2.75573141792967388112e-7) * zz + 2.48015872888517045348e-5) * zz -
                                                   1.38888888888730564116e-3) * zz + 4.16666666666665929218e-2);
    const std::int32_t q = (j >> 1) & 3;  // the quadrant
    const double sa = (q & 1) ? pc : ps, ca = (q & 1) ? ps : pc;
    s[i] = ((q & 2) ? -sa : sa) * (x[i] < 0 ? -1.0 : 1.0);
    c[i] = ((q + 1) & 2) ? -ca : ca;
  }
  if (all_small) return;
  for (int i = 0; i < n; ++i)
    if (!(std::abs(x[i]) <= 1e6)) s[i] = std::sin(x[i]), c[i] = std::cos(x[i]);
}

}  // namespace phri::kin
