// Force sensing against phri-sim's sensor: calibration by the polynomial model (Eq 5.1-5.5) and by
// the mass + CoM model, the run-time compensation, re-zeroing and the admittance.
#include "phri/force_sensing/admittance.hpp"
#include "phri/kinematics/kinematics.hpp"
#include "phri/sim/ft_sensor.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

namespace {
using namespace phri;
using namespace phri::force;

// The calibration routine's data: at each grid orientation (random yaw), the mean of 50 readings.
std::vector<Sample> collect(sim::FtSensorSim& sensor, int n_roll, int n_pitch, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::vector<Sample> out;
  for (const auto& [a, b] : sampleGrid(n_roll, n_pitch)) {
    Sample s;
    s.R = kin::rotationFromRpy(a, b, yaw(rng));
    for (int k = 0; k < 50; ++k) s.reading += sensor.read(s.R, Wrench::Zero(), 0.01) / 50.0;
    out.push_back(s);
  }
  return out;
}

struct Residual {
  double force_max = 0, torque_max = 0, force_rms = 0, torque_rms = 0;
};
// Over 200 random orientations, single readings, nothing touching: what is left after compensation.
Residual residual(sim::FtSensorSim& sensor, const Compensator& c) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  Residual r;
  for (int i = 0; i < 200; ++i) {
    const Mat3 R = kin::rotationFromRpy(M_PI * u(rng), 0.5 * M_PI * u(rng), M_PI * u(rng));
    const Wrench e = c.compensate(sensor.read(R, Wrench::Zero(), 0.01), R);
    r.force_max = std::max(r.force_max, e.head<3>().cwiseAbs().maxCoeff());
    r.torque_max = std::max(r.torque_max, e.tail<3>().cwiseAbs().maxCoeff());
    r.force_rms += e.head<3>().squaredNorm() / 600;
    r.torque_rms += e.tail<3>().squaredNorm() / 600;
  }
  r.force_rms = std::sqrt(r.force_rms), r.torque_rms = std::sqrt(r.torque_rms);
  return r;
}

TEST(Compensation, BothModelsMeetTheBoundsOn200RandomOrientations) {
  sim::FtSensorSim sensor(sim::FtSensorParams{}, 7);
  const auto samples = collect(sensor, 9, 7, 1);
  const Calibration poly = fitPolynomial(samples, 6, 4, "brush");
  const Calibration mass = fitMassCom(samples, "brush");
  Calibration none;
  none.model = ModelKind::None;
  const Residual rp = residual(sensor, Compensator(poly)), rm = residual(sensor, Compensator(mass)),
                 rn = residual(sensor, Compensator(none));
  std::printf("force_residual_max_n: polynomial %.4f, mass_com %.4f, none %.3f\n", rp.force_max, rm.force_max, rn.force_max);
  std::printf("force_residual_rms_n: polynomial %.4f, mass_com %.4f, none %.3f\n", rp.force_rms, rm.force_rms, rn.force_rms);
  std::printf("torque_residual_max_nm: polynomial %.5f, mass_com %.5f, none %.4f\n", rp.torque_max, rm.torque_max, rn.torque_max);
  std::printf("torque_residual_rms_nm: polynomial %.5f, mass_com %.5f, none %.4f\n", rp.torque_rms, rm.torque_rms, rn.torque_rms);
  std::printf("polynomial fit: condition %.1f, residual max Fz %.4f N\n", poly.report.condition, poly.report.residual_max[2]);
  // Degree 4 in roll cannot follow a full period of cos(alpha) closely enough (0.43 N, 0.17 N.m
  // here): the default is 6 in roll, 4 in pitch. Shown, not asserted:
  const Residual r44 = residual(sensor, Compensator(fitPolynomial(samples, 4, 4, "brush")));
  std::printf("polynomial 4 x 4: force max %.4f rms %.4f, torque max %.5f rms %.5f\n", r44.force_max, r44.force_rms,
              r44.torque_max, r44.torque_rms);
  EXPECT_LT(rp.force_max, 0.3);
  EXPECT_LT(rp.torque_max, 0.03);
  EXPECT_LT(rm.force_max, 0.3);
  EXPECT_LT(rm.torque_max, 0.03);
  EXPECT_GT(rn.force_max, 5.0);  // uncompensated: the plate alone moves Fz by ~10 N (Fig 5.2)
}

TEST(Compensation, TheErrataMinimumGridInterpolatesAndOneSampleLessIsRefused) {
  sim::FtSensorSim sensor(sim::FtSensorParams{}, 3);
  auto samples = collect(sensor, 5, 5, 2);
  const Calibration c = fitPolynomial(samples, 4, 4, "brush");
  EXPECT_EQ(c.report.samples, 25);
  EXPECT_LT(c.report.residual_max[2], 0.05);  // 25 x 25: an interpolation, up to the noise of the means
  samples.pop_back();
  try {
    fitPolynomial(samples, 4, 4, "brush");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "polynomial fit: expected at least 25 samples, got 24");
  }
}

TEST(Compensation, MassComRecoversTheToolAndPlateWeight) {
  sim::FtSensorParams p;
  sim::FtSensorSim sensor(p, 5);
  const Calibration c = fitMassCom(collect(sensor, 7, 5, 3), "brush");
  EXPECT_NEAR(c.weight_n, (p.plate_mass_kg + p.tool_mass_kg) * 9.81, 0.01);
}

TEST(Compensation, RezeroRemovesABiasDrift) {
  sim::FtSensorParams p;
  sim::FtSensorSim sensor(p, 5);
  Compensator c(fitPolynomial(collect(sensor, 9, 7, 4), 6, 4, "brush"));
  Wrench drift;
  drift << 0.7, -0.4, 0.9, 0.02, 0.01, -0.02;
  const Mat3 R = kin::rotationFromRpy(0.4, 0.9, -1.0);
  Wrench mean = Wrench::Zero();
  for (int k = 0; k < 100; ++k) mean += (sensor.read(R, Wrench::Zero(), 0.01) + drift) / 100.0;
  EXPECT_GT(c.compensate(mean, R).head<3>().norm(), 1.0);
  c.rezero(mean, R);
  const Mat3 R2 = kin::rotationFromRpy(-2.0, -0.3, 2.0);  // elsewhere too
  EXPECT_LT(c.compensate(sensor.read(R2, Wrench::Zero(), 0.01) + drift, R2).head<3>().cwiseAbs().maxCoeff(), 0.3);
}

TEST(Calibration, RoundTripsThroughYamlAndNamesErrors) {
  sim::FtSensorSim sensor(sim::FtSensorParams{}, 5);
  const Calibration c = fitPolynomial(collect(sensor, 9, 7, 4), 4, 4, "brush");
  const std::string file = ::testing::TempDir() + "phri_cal.yaml";
  writeCalibration(c, file);
  const Calibration back = loadCalibration(file);
  EXPECT_EQ(back.end_effector, "brush");
  const Mat3 R = kin::rotationFromRpy(0.3, -0.2, 1.0);
  EXPECT_NEAR((Compensator(back).predictedError(R) - Compensator(c).predictedError(R)).norm(), 0, 1e-9);
  {
    std::ofstream f(file);
    f << "end_effector: brush\nmodel: polynomial\ndegree_roll: 4\ndegree_pitch: 4\ncoefficients: [[1, 2]]\n"
         "residual_rms: [0, 0, 0, 0, 0, 0]\nresidual_max: [0, 0, 0, 0, 0, 0]\ncondition: 1\nsamples: 25\n";
  }
  try {
    loadCalibration(file);
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_EQ(std::string(e.what()), file + ":5: coefficients: expected 6 rows (Fx Fy Fz Tx Ty Tz), got 1");
  }
  // A failed write leaves the previous file untouched.
  const std::string before = [&] { std::ifstream f(file); return std::string(std::istreambuf_iterator<char>(f), {}); }();
  EXPECT_THROW(writeCalibration(c, ::testing::TempDir() + "no/such/dir/cal.yaml"), std::runtime_error);
  const std::string after = [&] { std::ifstream f(file); return std::string(std::istreambuf_iterator<char>(f), {}); }();
  EXPECT_EQ(before, after);
}

TEST(Admittance, AFiveNewtonPullMovesTheHandAlongItAndNoForceDoesNotDrift) {
  sim::FtSensorSim sensor(sim::FtSensorParams{}, 8);
  Compensator c(fitPolynomial(collect(sensor, 9, 7, 5), 6, 4, "hand"));
  AdmittanceParams ap;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  double max_drift = 0, min_cos = 1;
  for (int trial = 0; trial < 100; ++trial) {
    const Mat3 R = kin::rotationFromRpy(M_PI * u(rng), 0.5 * M_PI * u(rng), M_PI * u(rng));
    Vec3 dir(u(rng), u(rng), u(rng));
    dir.normalize();
    Admittance pull(ap), idle(ap);
    Wrench ext = Wrench::Zero();
    ext.head<3>() = 5.0 * dir;
    for (int k = 0; k < 100; ++k) {
      pull.step(c.compensate(sensor.read(R, ext, 0.01), R), true, 0.01);
      idle.step(c.compensate(sensor.read(R, Wrench::Zero(), 0.01), R), true, 0.01);
      max_drift = std::max(max_drift, idle.twist().head<3>().norm());
    }
    min_cos = std::min(min_cos, pull.twist().head<3>().normalized().dot(dir));
    EXPECT_GT(pull.twist().head<3>().norm(), 20.0);  // (5 - 1 N deadband per axis) * 8 mm/s/N
  }
  std::printf("pull direction: min cos %.4f; no-force drift max %.4f mm/s\n", min_cos, max_drift);
  EXPECT_GT(min_cos, 0.95);  // the per-axis deadband bends it slightly
  EXPECT_LT(max_drift, 1.0);
}

TEST(Admittance, StaleOrNonFiniteWrenchGivesZero) {
  Admittance a(AdmittanceParams{});
  Wrench w = Wrench::Zero();
  w[0] = 10;
  for (int k = 0; k < 50; ++k) a.step(w, true, 0.01);
  EXPECT_GT(a.twist()[0], 0);
  EXPECT_EQ(a.step(w, false, 0.01).norm(), 0.0);
  a.step(w, true, 0.01);
  w[1] = std::nan("");
  EXPECT_EQ(a.step(w, true, 0.01).norm(), 0.0);
}

// Past the VES's limits the hand stiffens: the linear gain is scaled by limit_gain_scale (the
// steady speed under the same pull too), the rotational gain is not.
TEST(Admittance, AtTheLimitsTheLinearGainIsScaled) {
  AdmittanceParams p;
  p.axes = {"vx", "vy", "vz", "wx", "wy", "wz"};
  p.limit_gain_scale = 0.4;
  Admittance free(p), stiff(p);
  Wrench w = Wrench::Zero();
  w[0] = 6, w[3] = 0.6;
  for (int k = 0; k < 200; ++k) free.step(w, true, 0.01), stiff.step(w, true, 0.01, true);
  EXPECT_NEAR(free.twist()[0], p.gain_mm_s_per_n * (6 - p.deadband_n), 1e-6);
  EXPECT_NEAR(stiff.twist()[0], 0.4 * free.twist()[0], 1e-6);
  EXPECT_NEAR(stiff.twist()[3], free.twist()[3], 1e-12);
  p.limit_gain_scale = 0;
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].message, "expected in (0, 1], got 0");
}

TEST(Admittance, ForceAxisMovesTowardTheSurfaceBelowTheSetpoint) {
  AdmittanceParams p;
  p.axes = {"vx", "vy"};
  p.force_axis = "fz";
  p.time_constant_s = 0;
  Admittance a(p);
  Wrench w = Wrench::Zero();
  w[2] = 0.5;  // light contact: press on (down)
  EXPECT_LT(a.step(w, true, 0.01)[2], 0);
  w[2] = 4;  // too hard: back off
  EXPECT_GT(a.step(w, true, 0.01)[2], 0);
  EXPECT_EQ(a.axisMask(), 0x7);
}
}  // namespace
