// The obstacle pulls on the link parts (see controller.hpp): the one loop of the controller whose
// cost grows with the obstacle count, so it runs on packets. A portable kernel on Eigen's packets
// (SSE2 on any x86-64, NEON on ARM) and, where the CPU has them, AVX2 + FMA intrinsics, chosen at
// run time: a Debian build targets the baseline ISA, the robot's computer usually has more.
// The AVX2 kernel uses intrinsics only (no Eigen code compiled for AVX2, so no inline function of
// the library exists in two instruction sets).
#include "phri/arm_control/controller.hpp"

#include <cmath>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define PHRI_OBSTACLE_KERNEL_AVX2 1
#endif

namespace phri::arm {

// The loops over the five parts are unrolled (#pragma GCC unroll): the accumulators then live in
// registers, not in stack arrays that the compiler would clear with a slow rep stos.
namespace {
constexpr int kFloatLanes = Eigen::internal::packet_traits<float>::size;  // 4 with SSE2, 8 with AVX
static_assert(kObstacleAlignment % kFloatLanes == 0 && kObstacleAlignment % 8 == 0 &&
              kMaxObstacles % kObstacleAlignment == 0);

// Constants shared by both kernels (single precision).
constexpr float kXMax = 41.0f;     // past x = 40 the modifier is below 1e-17
constexpr float kE40 = 2.35e17f;   // e^40
constexpr float kDMin = 1e-4f;     // on the skeleton (0.1 um) the direction is undefined

// What both kernels broadcast, prepared once in single precision: per part its start a, its
// direction b - a and 1 / |b - a|^2 (0 for a point: t = 0), and the avoidance parameters.
struct KernelInputs {
  float ax[kLinkParts], ay[kLinkParts], az[kLinkParts], bx[kLinkParts], by[kLinkParts], bz[kLinkParts];
  float inv_l2[kLinkParts];
  float k_off_mm, inv_k_r2_mm, k_r1;
  // The closest point's parameter along a part is clamped to [t_lo, t_hi]: [0, 1] on the part,
  // unbounded on its infinite line. Eq 4.32's exponent is (gap + k_off_exp) / K_r2: -K_off in
  // Fig 4.7's reading, +K_off as printed (gap - K_off and gap + (-K_off) are the same float).
  float t_lo, t_hi, k_off_exp;
};

KernelInputs kernelInputs(const std::array<LinkPart, kLinkParts>& parts, const ObstacleParams& op) {
  KernelInputs in{};
  for (std::size_t k = 0; k < kLinkParts; ++k) {
    const Vec3 ab = parts[k].b - parts[k].a;
    const double l2 = ab.squaredNorm();
    in.ax[k] = static_cast<float>(parts[k].a.x()), in.ay[k] = static_cast<float>(parts[k].a.y());
    in.az[k] = static_cast<float>(parts[k].a.z());
    in.bx[k] = static_cast<float>(ab.x()), in.by[k] = static_cast<float>(ab.y()), in.bz[k] = static_cast<float>(ab.z());
    in.inv_l2[k] = static_cast<float>(l2 > 1e-12 ? 1.0 / l2 : 0.0);
  }
  in.k_off_mm = static_cast<float>(op.k_off_mm);
  in.inv_k_r2_mm = static_cast<float>(1.0 / op.k_r2_mm);
  in.k_r1 = static_cast<float>(op.k_r1);
  in.t_lo = op.infinite_line ? -std::numeric_limits<float>::infinity() : 0.0f;
  in.t_hi = op.infinite_line ? std::numeric_limits<float>::infinity() : 1.0f;
  in.k_off_exp = op.printed_eq_4_32 ? in.k_off_mm : -in.k_off_mm;
  return in;
}

void pullsPortable(const KernelInputs& in, const ObstacleColumns& o, std::array<PartPull, kLinkParts>& out) {
  // One pass over the obstacles in Eigen's float packets (4 with SSE2, 8 with AVX), all parts per
  // packet of obstacles (independent chains that overlap the sqrt, exp and divide latencies), no
  // scratch arrays. Single precision is ample: the points come with tens of mm of noise and a
  // float resolves 1 um at 10 m; positions are taken relative to each part's start first, and the
  // sums are returned in double. The far padding points are out of range.
  namespace ei = Eigen::internal;
  using Packet = ei::packet_traits<float>::type;
  constexpr int K = kLinkParts;
  const auto f = [](float v) { return ei::pset1<Packet>(v); };
  Packet ax[K], ay[K], az[K], bx[K], by[K], bz[K], inv_l2[K];
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    ax[k] = f(in.ax[k]), ay[k] = f(in.ay[k]), az[k] = f(in.az[k]);
    bx[k] = f(in.bx[k]), by[k] = f(in.by[k]), bz[k] = f(in.bz[k]), inv_l2[k] = f(in.inv_l2[k]);
  }
  const Packet k_off = f(in.k_off_mm), inv_k_r2 = f(in.inv_k_r2_mm), k_r1 = f(in.k_r1);
  const Packet t_lo = f(in.t_lo), t_hi = f(in.t_hi), k_off_exp = f(in.k_off_exp);
  const Packet zero = f(0.0f), one = f(1.0f), x_max = f(kXMax), e_40 = f(kE40), d_min = f(kDMin);
  Packet fax[K], fay[K], faz[K], fbx[K], fby[K], fbz[K], nearest[K];
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    fax[k] = fay[k] = faz[k] = fbx[k] = fby[k] = fbz[k] = zero;
    nearest[k] = f(std::numeric_limits<float>::infinity());
  }
  for (int j = 0; j < o.padded; j += kFloatLanes) {
    const Packet X = ei::pload<Packet>(o.x_mm.data() + j), Y = ei::pload<Packet>(o.y_mm.data() + j);
    const Packet Z = ei::pload<Packet>(o.z_mm.data() + j), R = ei::pload<Packet>(o.radius_mm.data() + j);
#pragma GCC unroll 5
    for (int k = 0; k < K; ++k) {
      const Packet rx = ei::psub(X, ax[k]), ry = ei::psub(Y, ay[k]), rz = ei::psub(Z, az[k]);
      // Closest point (the thesis uses the infinite line, Eq 4.19-4.22), clamped to the part.
      Packet t = ei::pmul(ei::padd(ei::pmul(rx, bx[k]), ei::padd(ei::pmul(ry, by[k]), ei::pmul(rz, bz[k]))), inv_l2[k]);
      t = ei::pmin(ei::pmax(t, t_lo), t_hi);
      const Packet ex = ei::psub(rx, ei::pmul(t, bx[k]));
      const Packet ey = ei::psub(ry, ei::pmul(t, by[k]));
      const Packet ez = ei::psub(rz, ei::pmul(t, bz[k]));
      const Packet d = ei::psqrt(ei::padd(ei::pmul(ex, ex), ei::padd(ei::pmul(ey, ey), ei::pmul(ez, ez))));
      const Packet gap = ei::psub(d, R);
      nearest[k] = ei::pmin(nearest[k], gap);
      const Packet e = ei::pexp(ei::pmin(ei::pmul(ei::padd(gap, k_off_exp), inv_k_r2), x_max));
      const Packet s = ei::pmax(ei::padd(k_off, gap), one);  // Eq 4.16's denominator, at least 1
      Packet c = ei::pdiv(k_r1, ei::pmul(ei::pmul(ei::padd(one, e), ei::pmul(s, s)), ei::pmax(d, d_min)));
      c = ei::pand(c, ei::pand(ei::pcmp_lt(e, e_40), ei::pcmp_le(d_min, d)));
      const Packet cb = ei::pmul(c, t), ca = ei::psub(c, cb);
      fax[k] = ei::padd(fax[k], ei::pmul(ca, ex)), fay[k] = ei::padd(fay[k], ei::pmul(ca, ey));
      faz[k] = ei::padd(faz[k], ei::pmul(ca, ez)), fbx[k] = ei::padd(fbx[k], ei::pmul(cb, ex));
      fby[k] = ei::padd(fby[k], ei::pmul(cb, ey)), fbz[k] = ei::padd(fbz[k], ei::pmul(cb, ez));
    }
  }
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    PartPull& r = out[static_cast<std::size_t>(k)];
    r.on_a = Vec3(ei::predux(fax[k]), ei::predux(fay[k]), ei::predux(faz[k]));
    r.on_b = Vec3(ei::predux(fbx[k]), ei::predux(fby[k]), ei::predux(fbz[k]));
    r.nearest_gap_mm = o.count > 0 ? static_cast<double>(ei::predux_min(nearest[k])) : std::numeric_limits<double>::infinity();
  }
}

#ifdef PHRI_OBSTACLE_KERNEL_AVX2
// e^x for x in [-87, 88] (Cephes' expf: x = n ln 2 + r, |r| <= ln 2 / 2, a degree-7 polynomial in
// r, 2^n into the exponent): relative error below 2e-7, like Eigen's float exp.
__attribute__((target("avx2,fma"))) inline __m256 exp8(__m256 x) {
  x = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-87.0f)), _mm256_set1_ps(88.0f));
  const __m256 n = _mm256_round_ps(_mm256_mul_ps(x, _mm256_set1_ps(1.44269504088896341f)),
                                   _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256 r = _mm256_fnmadd_ps(n, _mm256_set1_ps(0.693359375f), x);
  r = _mm256_fnmadd_ps(n, _mm256_set1_ps(-2.12194440e-4f), r);
  __m256 p = _mm256_set1_ps(1.9875691500e-4f);
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.3981999507e-3f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(8.3334519073e-3f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(4.1665795894e-2f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.6666665459e-1f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(5.0000001201e-1f));
  p = _mm256_fmadd_ps(p, _mm256_mul_ps(r, r), _mm256_add_ps(r, _mm256_set1_ps(1.0f)));
  const __m256i two_n = _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127)), 23);
  return _mm256_mul_ps(p, _mm256_castsi256_ps(two_n));
}

// Eight sums at once: lane i of the result is the sum of v[i]'s lanes (a transposing hadd tree).
__attribute__((target("avx2,fma"))) inline __m256 sums8(const __m256 (&v)[8]) {
  const __m256 u0 = _mm256_hadd_ps(_mm256_hadd_ps(v[0], v[1]), _mm256_hadd_ps(v[2], v[3]));
  const __m256 u1 = _mm256_hadd_ps(_mm256_hadd_ps(v[4], v[5]), _mm256_hadd_ps(v[6], v[7]));
  return _mm256_add_ps(_mm256_permute2f128_ps(u0, u1, 0x20), _mm256_permute2f128_ps(u0, u1, 0x31));
}

__attribute__((target("avx2,fma"))) inline double min8(__m256 v) {
  const __m128 s = _mm_min_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  const __m128 h = _mm_min_ps(s, _mm_movehl_ps(s, s));
  return static_cast<double>(_mm_cvtss_f32(_mm_min_ss(h, _mm_shuffle_ps(h, h, 1))));
}

// The same arithmetic as pullsPortable, 8 obstacles per packet, with fused multiply-adds.
__attribute__((target("avx2,fma"))) void pullsAvx2(const KernelInputs& in, const ObstacleColumns& o,
                                                   std::array<PartPull, kLinkParts>& out) {
  constexpr int K = kLinkParts;
  __m256 ax[K], ay[K], az[K], bx[K], by[K], bz[K], inv_l2[K];
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    ax[k] = _mm256_set1_ps(in.ax[k]), ay[k] = _mm256_set1_ps(in.ay[k]), az[k] = _mm256_set1_ps(in.az[k]);
    bx[k] = _mm256_set1_ps(in.bx[k]), by[k] = _mm256_set1_ps(in.by[k]), bz[k] = _mm256_set1_ps(in.bz[k]);
    inv_l2[k] = _mm256_set1_ps(in.inv_l2[k]);
  }
  const __m256 k_off = _mm256_set1_ps(in.k_off_mm), inv_k_r2 = _mm256_set1_ps(in.inv_k_r2_mm);
  const __m256 k_r1 = _mm256_set1_ps(in.k_r1);
  const __m256 t_lo = _mm256_set1_ps(in.t_lo), t_hi = _mm256_set1_ps(in.t_hi), k_off_exp = _mm256_set1_ps(in.k_off_exp);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256 x_max = _mm256_set1_ps(kXMax), e_40 = _mm256_set1_ps(kE40), d_min = _mm256_set1_ps(kDMin);
  __m256 fax[K], fay[K], faz[K], fbx[K], fby[K], fbz[K], nearest[K];
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    fax[k] = fay[k] = faz[k] = fbx[k] = fby[k] = fbz[k] = zero;
    nearest[k] = _mm256_set1_ps(std::numeric_limits<float>::infinity());
  }
  for (int j = 0; j < o.padded; j += 8) {
    const __m256 X = _mm256_load_ps(o.x_mm.data() + j), Y = _mm256_load_ps(o.y_mm.data() + j);
    const __m256 Z = _mm256_load_ps(o.z_mm.data() + j), R = _mm256_load_ps(o.radius_mm.data() + j);
#pragma GCC unroll 5
    for (int k = 0; k < K; ++k) {
      const __m256 rx = _mm256_sub_ps(X, ax[k]), ry = _mm256_sub_ps(Y, ay[k]), rz = _mm256_sub_ps(Z, az[k]);
      __m256 t = _mm256_mul_ps(_mm256_fmadd_ps(rx, bx[k], _mm256_fmadd_ps(ry, by[k], _mm256_mul_ps(rz, bz[k]))), inv_l2[k]);
      t = _mm256_min_ps(_mm256_max_ps(t, t_lo), t_hi);
      const __m256 ex = _mm256_fnmadd_ps(t, bx[k], rx), ey = _mm256_fnmadd_ps(t, by[k], ry);
      const __m256 ez = _mm256_fnmadd_ps(t, bz[k], rz);
      const __m256 d = _mm256_sqrt_ps(_mm256_fmadd_ps(ex, ex, _mm256_fmadd_ps(ey, ey, _mm256_mul_ps(ez, ez))));
      const __m256 gap = _mm256_sub_ps(d, R);
      nearest[k] = _mm256_min_ps(nearest[k], gap);
      const __m256 e = exp8(_mm256_min_ps(_mm256_mul_ps(_mm256_add_ps(gap, k_off_exp), inv_k_r2), x_max));
      const __m256 s = _mm256_max_ps(_mm256_add_ps(k_off, gap), one);
      __m256 c = _mm256_div_ps(k_r1, _mm256_mul_ps(_mm256_mul_ps(_mm256_add_ps(one, e), _mm256_mul_ps(s, s)),
                                                   _mm256_max_ps(d, d_min)));
      c = _mm256_and_ps(c, _mm256_and_ps(_mm256_cmp_ps(e, e_40, _CMP_LT_OQ), _mm256_cmp_ps(d_min, d, _CMP_LE_OQ)));
      const __m256 cb = _mm256_mul_ps(c, t), ca = _mm256_sub_ps(c, cb);
      fax[k] = _mm256_fmadd_ps(ca, ex, fax[k]), fay[k] = _mm256_fmadd_ps(ca, ey, fay[k]);
      faz[k] = _mm256_fmadd_ps(ca, ez, faz[k]), fbx[k] = _mm256_fmadd_ps(cb, ex, fbx[k]);
      fby[k] = _mm256_fmadd_ps(cb, ey, fby[k]), fbz[k] = _mm256_fmadd_ps(cb, ez, fbz[k]);
    }
  }
  // The 30 sums in four transposed batches of eight.
  __m256 acc[32];
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    acc[6 * k + 0] = fax[k], acc[6 * k + 1] = fay[k], acc[6 * k + 2] = faz[k];
    acc[6 * k + 3] = fbx[k], acc[6 * k + 4] = fby[k], acc[6 * k + 5] = fbz[k];
  }
  acc[30] = acc[31] = zero;
  alignas(32) float sums[32];
  for (int batch = 0; batch < 4; ++batch)
    _mm256_store_ps(sums + 8 * batch, sums8(*reinterpret_cast<const __m256(*)[8]>(acc + 8 * batch)));
#pragma GCC unroll 5
  for (int k = 0; k < K; ++k) {
    PartPull& r = out[static_cast<std::size_t>(k)];
    const float* v = sums + 6 * k;
    r.on_a = Vec3(v[0], v[1], v[2]);
    r.on_b = Vec3(v[3], v[4], v[5]);
    r.nearest_gap_mm = o.count > 0 ? min8(nearest[k]) : std::numeric_limits<double>::infinity();
  }
}
#endif

// The clearance stage's segment gaps (SegmentGaps), portable: Eigen's packets, an exact square
// root, then a bit per point below the influence distance.
void segmentGapsPortable(const SegmentInputs& in, const ObstacleColumns& o, SegmentGaps& out) {
  using Col = Eigen::Map<const Eigen::Array<float, Eigen::Dynamic, 1>, Eigen::Aligned64>;
  using Out = Eigen::Map<Eigen::Array<float, Eigen::Dynamic, 1>, Eigen::Aligned64>;
  const int P = o.padded;
  const Col X(o.x_mm.data(), P), Y(o.y_mm.data(), P), Z(o.z_mm.data(), P), R(o.radius_mm.data(), P);
  alignas(64) std::array<float, kMaxObstacles> t_buf;
  Out T(t_buf.data(), P);
  for (std::size_t k = 0; k < 3; ++k) {
    out.within[k].fill(0);
    if (!in.on[k]) continue;
    const float ax = in.ax[k], ay = in.ay[k], az = in.az[k], bx = in.bx[k], by = in.by[k], bz = in.bz[k];
    Out G(out.gap_mm[k].data(), P);
    T = (((X - ax) * bx + (Y - ay) * by + (Z - az) * bz) * in.inv_l2[k]).max(0.0f).min(1.0f);
    G = (T * bx - (X - ax)).square() + (T * by - (Y - ay)).square() + (T * bz - (Z - az)).square();
    // The exact square root (Eigen's packet sqrt is an approximation whose last bits differ between
    // CPU makers), so that which points are candidates does not depend on the CPU.
    for (int j = 0; j < P; ++j) t_buf[static_cast<std::size_t>(j)] = std::sqrt(G[j]);
    G = T - R - in.link_mm;
    for (int j = 0; j < o.count; ++j)
      if (out.gap_mm[k][static_cast<std::size_t>(j)] < in.influence_mm) out.within[k][static_cast<std::size_t>(j >> 6)] |= std::uint64_t{1} << (j & 63);
  }
}

#ifdef PHRI_OBSTACLE_KERNEL_AVX2
// The same operations, 8 points per packet, no FMA (so the same floats); the bits from a compare.
__attribute__((target("avx2"))) void segmentGapsAvx2(const SegmentInputs& in, const ObstacleColumns& o, SegmentGaps& out) {
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256 link = _mm256_set1_ps(in.link_mm), influence = _mm256_set1_ps(in.influence_mm);
  for (std::size_t k = 0; k < 3; ++k) {
    out.within[k].fill(0);
    if (!in.on[k]) continue;
    const __m256 ax = _mm256_set1_ps(in.ax[k]), ay = _mm256_set1_ps(in.ay[k]), az = _mm256_set1_ps(in.az[k]);
    const __m256 bx = _mm256_set1_ps(in.bx[k]), by = _mm256_set1_ps(in.by[k]), bz = _mm256_set1_ps(in.bz[k]);
    const __m256 il2 = _mm256_set1_ps(in.inv_l2[k]);
    for (int j = 0; j < o.padded; j += 8) {
      const __m256 rx = _mm256_sub_ps(_mm256_load_ps(o.x_mm.data() + j), ax);
      const __m256 ry = _mm256_sub_ps(_mm256_load_ps(o.y_mm.data() + j), ay);
      const __m256 rz = _mm256_sub_ps(_mm256_load_ps(o.z_mm.data() + j), az);
      __m256 t = _mm256_mul_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(rx, bx), _mm256_mul_ps(ry, by)), _mm256_mul_ps(rz, bz)), il2);
      t = _mm256_min_ps(_mm256_max_ps(t, zero), one);
      const __m256 dx = _mm256_sub_ps(_mm256_mul_ps(t, bx), rx), dy = _mm256_sub_ps(_mm256_mul_ps(t, by), ry);
      const __m256 dz = _mm256_sub_ps(_mm256_mul_ps(t, bz), rz);
      const __m256 d = _mm256_sqrt_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz)));
      const __m256 gap = _mm256_sub_ps(_mm256_sub_ps(d, _mm256_load_ps(o.radius_mm.data() + j)), link);
      _mm256_store_ps(out.gap_mm[k].data() + j, gap);
      std::uint64_t bits = static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_cmp_ps(gap, influence, _CMP_LT_OQ)));
      if (o.count - j < 8) bits &= (std::uint64_t{1} << (o.count - j)) - 1;  // not the padding
      out.within[k][static_cast<std::size_t>(j >> 6)] |= bits << (j & 63);
    }
  }
}
#endif

ObstacleKernel detectBestKernel() {
#ifdef PHRI_OBSTACLE_KERNEL_AVX2
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return ObstacleKernel::Avx2;
#endif
  return ObstacleKernel::Portable;
}
}  // namespace

ObstacleKernel bestObstacleKernel() {
  static const ObstacleKernel best = detectBestKernel();
  return best;
}

bool obstacleKernelAvailable(ObstacleKernel kernel) {
  return kernel == ObstacleKernel::Portable || bestObstacleKernel() == ObstacleKernel::Avx2;
}

int obstacleKernelLanes(ObstacleKernel kernel) { return kernel == ObstacleKernel::Avx2 ? 8 : kFloatLanes; }

const char* toString(ObstacleKernel kernel) { return kernel == ObstacleKernel::Avx2 ? "avx2" : "portable"; }

void ObstacleColumns::assign(const std::array<Obstacle, kMaxObstacles>& obstacles, int n) {
  count = n;
  const int lanes = obstacleKernelLanes(bestObstacleKernel());
  padded = (n + lanes - 1) / lanes * lanes;  // whole packets of the kernel in use
  for (int j = 0; j < n; ++j) {
    const Obstacle& o = obstacles[static_cast<std::size_t>(j)];
    x_mm[static_cast<std::size_t>(j)] = static_cast<float>(o.position_mm.x());
    y_mm[static_cast<std::size_t>(j)] = static_cast<float>(o.position_mm.y());
    z_mm[static_cast<std::size_t>(j)] = static_cast<float>(o.position_mm.z());
    radius_mm[static_cast<std::size_t>(j)] = static_cast<float>(o.radius_mm);
  }
  for (int j = n; j < padded; ++j) {
    x_mm[static_cast<std::size_t>(j)] = kFarAway_mm;
    y_mm[static_cast<std::size_t>(j)] = 0;
    z_mm[static_cast<std::size_t>(j)] = 0, radius_mm[static_cast<std::size_t>(j)] = 0;
  }
}

void obstaclePulls(const std::array<LinkPart, kLinkParts>& parts, const ObstacleParams& params,
                   const ObstacleColumns& obstacles, std::array<PartPull, kLinkParts>& out, ObstacleKernel kernel) {
  const KernelInputs in = kernelInputs(parts, params);
#ifdef PHRI_OBSTACLE_KERNEL_AVX2
  if (kernel == ObstacleKernel::Avx2 && obstacles.padded % 8 == 0 && obstacleKernelAvailable(kernel)) {
    pullsAvx2(in, obstacles, out);
    return;
  }
#endif
  (void)kernel;
  pullsPortable(in, obstacles, out);
}

void segmentGaps(const SegmentInputs& in, const ObstacleColumns& obstacles, SegmentGaps& out, ObstacleKernel kernel) {
#ifdef PHRI_OBSTACLE_KERNEL_AVX2
  if (kernel == ObstacleKernel::Avx2 && obstacles.padded % 8 == 0 && obstacleKernelAvailable(kernel)) {
    segmentGapsAvx2(in, obstacles, out);
    return;
  }
#endif
  (void)kernel;
  segmentGapsPortable(in, obstacles, out);
}

}  // namespace phri::arm
