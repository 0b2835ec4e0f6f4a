// The numerical singularity search (section 3.3.5): it recovers Table 3.5 for the LWA from random
// starts, and every family it reports, for the LWA and the 11-DOF chain, is singular whatever the
// other joints and minimal, judged with Orocos KDL's Jacobian (an independent formulation).
#include "kdl_chain.hpp"
#include "phri/kinematics/singularity_search.hpp"
#include "test_util.hpp"

#include <kdl/chainjnttojacsolver.hpp>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

// sigma_min of KDL's Jacobian, linear rows scaled as the search scales them.
double kdlSigmaMin(const ChainModel& m, KDL::ChainJntToJacSolver& solver, const JointVector& q) {
  KDL::JntArray qk(static_cast<unsigned>(m.nq()));
  for (int i = 0; i < m.nq(); ++i) qk(static_cast<unsigned>(i)) = q[i];
  KDL::Jacobian J(static_cast<unsigned>(m.nq()));
  EXPECT_GE(solver.JntToJac(qk, J), 0);
  Eigen::MatrixXd w = J.data;
  w.topRows(3) /= m.pinv().length_scale_mm;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(w).singularValues()[5];
}

// Every family: singular for 300 random draws of its free joints; freeing any one of its joints
// leaves some draw clearly regular (so no joint of it is superfluous).
void checkFamilies(const ChainModel& model, const SingularitySearchResult& r) {
  const KDL::Chain chain = toKdl(model);
  KDL::ChainJntToJacSolver solver(chain);
  std::mt19937 rng(335);
  for (const auto& f : r.families) {
    if (!f.related.empty()) {
      // A relation: singular wherever it holds (the first related joint drawn, the second from it).
      ASSERT_EQ(f.related.size(), 2u);
      ASSERT_NE(f.relation_sign, 0);
      for (int t = 0; t < 300; ++t) {
        JointVector q = randomQ(model, rng);
        for (const auto& [j, v] : f.joints) q[j] = v;
        q[f.related[1]] = wrapAngle(f.relation_sign * (f.relation_rad - q[f.related[0]]));
        if (q[f.related[1]] > model.limits()[static_cast<std::size_t>(f.related[1])].max_rad) q[f.related[1]] -= M_PI;
        if (q[f.related[1]] < model.limits()[static_cast<std::size_t>(f.related[1])].min_rad) q[f.related[1]] += M_PI;
        ASSERT_LT(kdlSigmaMin(model, solver, q), 1e-6) << "relation of q" << f.related[0] + 1 << " and q" << f.related[1] + 1;
      }
      continue;
    }
    std::string name;
    for (const auto& [j, v] : f.joints) name += " q" + std::to_string(j + 1) + "=" + std::to_string(v / kDeg);
    for (int t = 0; t < 300; ++t) {
      JointVector q = randomQ(model, rng);
      for (const auto& [j, v] : f.joints) q[j] = v;
      ASSERT_LT(kdlSigmaMin(model, solver, q), 1e-6) << name;
    }
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      double largest = 0;
      for (int t = 0; t < 300; ++t) {
        JointVector q = randomQ(model, rng);
        for (std::size_t i = 0; i < f.joints.size(); ++i)
          if (i != k) q[f.joints[i].first] = f.joints[i].second;
        largest = std::max(largest, kdlSigmaMin(model, solver, q));
      }
      EXPECT_GT(largest, 1e-3) << name << " without q" << f.joints[k].first + 1;
    }
  }
}

TEST(SingularitySearch, RecoversTable35ForTheLwa) {
  const ChainModel model = loadRobot("aros");
  SingularitySearchSettings s;
  s.starts = 600;
  const auto r = searchSingularities(model, s);
  EXPECT_TRUE(r.not_found.empty()) << r.not_found.size() << " of Table 3.5 not found, first " << r.not_found.front();
  ASSERT_EQ(r.families.size(), 6u);
  for (const auto& f : r.families) EXPECT_FALSE(f.listed_as.empty()) << "found a family Table 3.5 does not list";
  EXPECT_GT(r.converged, s.starts / 2);
  EXPECT_EQ(r.unidentified, 0);
  checkFamilies(model, r);
}

TEST(SingularitySearch, TheElevenJointChainsFamiliesAreSingularAndMinimal) {
  const ChainModel model = loadRobot("aros11");
  SingularitySearchSettings s;
  s.starts = 300;
  const auto r = searchSingularities(model, s);
  EXPECT_FALSE(r.families.empty());
  checkFamilies(model, r);
}

// A listed condition that is no singularity is reported as not found.
TEST(SingularitySearch, AWrongListedConditionIsNotFound) {
  std::ifstream in(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string key = "singularities:\n";
  yaml.insert(yaml.find(key) + key.size(), "  - {name: not_singular, joints: [{joint: 1, deg: 10}]}\n");
  const ChainModel model = ChainModel::fromYamlString(yaml);
  SingularitySearchSettings s;
  s.starts = 200;
  const auto r = searchSingularities(model, s);
  ASSERT_FALSE(r.not_found.empty());
  EXPECT_EQ(r.not_found.front(), "not_singular");
}
}  // namespace
