#include "phri/kinematics/singularity_search.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <random>

namespace phri::kin {

double scaledSigmaMin(const ChainModel& model, ChainData& data, const JointVector& q) {
  forwardKinematics(model, data, q);
  computeJacobian(model, data);
  Jacobian wj = data.J;
  wj.topRows<3>() /= model.pinv().length_scale_mm;
  const Eigen::JacobiSVD<Jacobian> svd(wj);
  return svd.singularValues().size() >= 6 ? svd.singularValues()[5] : 0.0;
}

namespace {

JointVector randomWithin(const ChainModel& m, std::mt19937& rng) {
  JointVector q(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const auto& l = m.limits()[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
  }
  return q;
}

void clampToLimits(const ChainModel& m, JointVector& q) {
  for (int i = 0; i < m.nq(); ++i) {
    const auto& l = m.limits()[static_cast<std::size_t>(i)];
    q[i] = std::clamp(q[i], l.min_rad, l.max_rad);
  }
}

// Newton's least-norm step toward sigma = 0 (one scalar equation in n unknowns), halved until
// sigma decreases. sigma is a cone around the singular set, not smooth on it: the difference step
// (1 % of sigma) stays inside the distance to it, about sigma / |grad| with |grad| of order 1.
// Only the joints marked in `moves` move (all when null).
bool descend(const ChainModel& m, ChainData& d, JointVector& q, const SingularitySearchSettings& s,
             const std::vector<bool>* moves = nullptr) {
  const int n = m.nq();
  double sigma = scaledSigmaMin(m, d, q);
  JointVector g(n), x(n);
  for (int it = 0; it < s.max_iterations && sigma > s.converged_sigma; ++it) {
    const double h = std::clamp(0.01 * sigma, 1e-13, 1e-6);
    for (int j = 0; j < n; ++j) {
      if (moves && !(*moves)[static_cast<std::size_t>(j)]) {
        g[j] = 0;
        continue;
      }
      x = q;
      x[j] = q[j] + h;
      const double up = scaledSigmaMin(m, d, x);
      x[j] = q[j] - h;
      g[j] = (up - scaledSigmaMin(m, d, x)) / (2 * h);
    }
    const double g2 = g.squaredNorm();
    if (!(g2 > 0) || !std::isfinite(g2)) return false;
    JointVector step = -(sigma / g2) * g;
    if (step.norm() > 0.3) step *= 0.3 / step.norm();
    bool better = false;
    for (int k = 0; k < 30 && !better; ++k, step *= 0.5) {
      x = q + step;
      clampToLimits(m, x);
      const double sx = scaledSigmaMin(m, d, x);
      if (sx < sigma) q = x, sigma = sx, better = true;
    }
    if (!better) return false;
  }
  return sigma <= s.converged_sigma;
}

// Whether the joints marked fixed, at q's values, keep the Jacobian singular for random values
// of all the others.
bool staysSingular(const ChainModel& m, ChainData& d, const JointVector& q, const std::vector<bool>& fixed,
                   std::mt19937& rng, const SingularitySearchSettings& s) {
  for (int t = 0; t < s.family_samples; ++t) {
    JointVector x = randomWithin(m, rng);
    for (int j = 0; j < m.nq(); ++j)
      if (fixed[static_cast<std::size_t>(j)]) x[j] = q[j];
    if (!(scaledSigmaMin(m, d, x) <= s.family_sigma)) return false;
  }
  return true;
}

bool sameFamily(const std::vector<std::pair<int, double>>& a, const std::vector<std::pair<int, double>>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].first != b[i].first || std::abs(wrapAngle(a[i].second - b[i].second)) > tol) return false;
  return true;
}

// Whether two joints a, b of a point's fewest joints are singular only in combination: the others
// fixed at q's values, q_a drawn at random and q_b from q_a + sign q_b = q's own, the rest random.
bool relationHolds(const ChainModel& m, ChainData& d, const JointVector& q, const std::vector<bool>& fixed, int a, int b,
                   int sign, std::mt19937& rng, const SingularitySearchSettings& s) {
  const double c = q[a] + sign * q[b];
  const auto& la = m.limits()[static_cast<std::size_t>(a)];
  const auto& lb = m.limits()[static_cast<std::size_t>(b)];
  int drawn = 0;
  for (int tries = 0; tries < 20 * s.family_samples && drawn < s.family_samples; ++tries) {
    JointVector x = randomWithin(m, rng);
    for (int j = 0; j < m.nq(); ++j)
      if (fixed[static_cast<std::size_t>(j)]) x[j] = q[j];
    x[a] = std::uniform_real_distribution<double>(la.min_rad, la.max_rad)(rng);
    x[b] = wrapAngle(sign * (c - x[a]));
    if (x[b] < lb.min_rad || x[b] > lb.max_rad) continue;
    ++drawn;
    if (!(scaledSigmaMin(m, d, x) <= s.family_sigma)) return false;
  }
  return drawn == s.family_samples;
}

bool sameRelation(const FoundFamily& f, const std::vector<int>& related, int sign, double rad, double tol) {
  return f.related == related && f.relation_sign == sign && std::abs(std::remainder(f.relation_rad - rad, M_PI)) <= tol;
}

}  // namespace

SingularitySearchResult searchSingularities(const ChainModel& model, const SingularitySearchSettings& s) {
  ChainData data(model);
  std::mt19937 starts(s.seed), draws(s.seed ^ 0x9e3779b9u);
  SingularitySearchResult r;
  const int n = model.nq();
  for (int k = 0; k < s.starts; ++k) {
    JointVector q = randomWithin(model, starts);
    ++r.descents;
    if (!descend(model, data, q, s)) continue;
    ++r.converged;
    // The fewest joints (greedy: each one freed if the rest still keep it singular). Near where two
    // families meet sigma is of second order and the descent ends farther from either: the joints
    // found are then descended again alone, the others drawn at random (sigma of first order
    // there), and the fewest found again, until they no longer change.
    std::vector<bool> fixed(static_cast<std::size_t>(n), true), before;
    for (int round = 0; round < 3 && fixed != before; ++round) {
      if (round > 0) {
        JointVector p = randomWithin(model, draws);
        for (int j = 0; j < n; ++j)
          if (fixed[static_cast<std::size_t>(j)]) p[j] = q[j];
        if (!descend(model, data, p, s, &fixed)) break;
        q = p;
      }
      before = fixed;
      std::fill(fixed.begin(), fixed.end(), true);
      for (int j = 0; j < n; ++j) {
        fixed[static_cast<std::size_t>(j)] = false;
        if (!staysSingular(model, data, q, fixed, draws, s)) fixed[static_cast<std::size_t>(j)] = true;
      }
    }
    if (std::count(fixed.begin(), fixed.end(), true) == n) {
      ++r.unidentified;
      continue;
    }
    // Two of them singular only in combination (a sum or difference of parallel axes' angles).
    std::vector<int> related;
    int sign = 0;
    double rad = 0;
    for (int a = 0; a < n && related.empty(); ++a)
      for (int b = a + 1; b < n && related.empty(); ++b) {
        if (!fixed[static_cast<std::size_t>(a)] || !fixed[static_cast<std::size_t>(b)]) continue;
        std::vector<bool> rest = fixed;
        rest[static_cast<std::size_t>(a)] = rest[static_cast<std::size_t>(b)] = false;
        for (const int sg : {1, -1})
          if (related.empty() && relationHolds(model, data, q, rest, a, b, sg, draws, s)) {
            related = {a, b}, sign = sg, rad = std::remainder(q[a] + sg * q[b], M_PI);
            fixed = rest;
          }
      }
    std::vector<std::pair<int, double>> joints;
    for (int j = 0; j < n; ++j)
      if (fixed[static_cast<std::size_t>(j)]) joints.emplace_back(j, q[j]);
    auto it = std::find_if(r.families.begin(), r.families.end(), [&](const FoundFamily& f) {
      return sameFamily(f.joints, joints, s.same_value_rad) &&
             (related.empty() ? f.related.empty() : sameRelation(f, related, sign, rad, s.same_value_rad));
    });
    if (it != r.families.end()) {
      ++it->points;
      continue;
    }
    r.families.push_back({joints, related, sign, rad, 1, ""});
  }
  std::sort(r.families.begin(), r.families.end(), [](const FoundFamily& a, const FoundFamily& b) {
    if (a.joints.size() != b.joints.size()) return a.joints.size() < b.joints.size();
    return a.joints < b.joints;
  });
  for (const auto& c : model.singularities()) {
    auto listed = c.joints;
    std::sort(listed.begin(), listed.end());
    bool found = false;
    for (auto& f : r.families)
      if (f.related.empty() && sameFamily(f.joints, listed, 1e-4)) f.listed_as = c.name, found = true;
    if (!found) r.not_found.push_back(c.name);
  }
  return r;
}

}  // namespace phri::kin
