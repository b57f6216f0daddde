// Force plates against closed forms: a known ground reaction at a known point with a known free
// moment is turned into what each plate TYPE records (by the plate geometry alone, not by the
// reader's formulas), and the reader must give the wrench, CoP and free moment back.

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "io/c3d/force_plates.h"

namespace zmpkit::io::c3d {
namespace {

// An AMTI-style plate 0.4 x 0.6 m centred at (1.0, 0.5, 0) in a Z-up lab, its z axis down: corner 1
// in the plate's +x+y quadrant, then -x+y, -x-y, +x-y.
ForcePlate MakePlate(int type) {
  ForcePlate plate;
  plate.type = type;
  const double cx = 1.0, cy = 0.5;
  plate.corners_W.col(0) = Eigen::Vector3d(cx + 0.2, cy - 0.3, 0);
  plate.corners_W.col(1) = Eigen::Vector3d(cx - 0.2, cy - 0.3, 0);
  plate.corners_W.col(2) = Eigen::Vector3d(cx - 0.2, cy + 0.3, 0);
  plate.corners_W.col(3) = Eigen::Vector3d(cx + 0.2, cy + 0.3, 0);
  const std::size_t n = type == 3 ? 8 : 6;
  for (std::size_t k = 0; k < n; ++k) plate.channels.push_back(k);
  return plate;
}

struct Truth {
  Eigen::Vector3d G_W{12.0, -25.0, 640.0};  // ground reaction on the subject [N]
  Eigen::Vector3d p_W{1.07, 0.41, 0.0};     // CoP on the surface
  double tau{3.5};                          // free moment on the subject about lab z [N·m]
};

void ExpectRecovered(const ForcePlate& plate, const Eigen::MatrixXd& analog, const Truth& truth, double tol) {
  const PlateSeries s = ComputePlateSeries(plate, analog, 10.0);
  ASSERT_EQ(s.force_W.cols(), 1);
  EXPECT_LT((s.force_W.col(0) - truth.G_W).norm(), tol * 1e3) << s.force_W.col(0).transpose();
  EXPECT_LT((s.cop_W.col(0) - truth.p_W).norm(), tol) << s.cop_W.col(0).transpose();
  EXPECT_LT((s.free_moment_W.col(0) - Eigen::Vector3d(0, 0, truth.tau)).norm(), tol * 1e2) << s.free_moment_W.col(0).transpose();
  const Eigen::Vector3d M_O = truth.p_W.cross(truth.G_W) + Eigen::Vector3d(0, 0, truth.tau);
  EXPECT_LT((s.moment_W.col(0) - M_O).norm(), tol * 1e3) << s.moment_W.col(0).transpose();
}

// The plate's own reading of the truth: force and moment about its transducer origin, in plate axes.
void PlateReading(const ForcePlate& plate, const Truth& truth, const Eigen::Vector3d& origin_P, Eigen::Vector3d& F_P,
                  Eigen::Vector3d& M_P) {
  const Eigen::Matrix3d R = PlateRotation(plate.corners_W);
  const Eigen::Vector3d centre = plate.corners_W.rowwise().mean();
  const Eigen::Vector3d transducer_W = centre - R * origin_P;  // ORIGIN: transducer -> surface centre
  F_P = R.transpose() * truth.G_W;
  M_P = R.transpose() * ((truth.p_W - transducer_W).cross(truth.G_W) + Eigen::Vector3d(0, 0, truth.tau));
}

TEST(C3dPlates, PlateFrameFromCornersHasZDownForAmtiCornerOrder) {
  const Eigen::Matrix3d R = PlateRotation(MakePlate(2).corners_W);
  EXPECT_TRUE(R.isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12)) << R;
}

TEST(C3dPlates, Type2CopForceAndFreeMomentMatchTheClosedForm) {
  ForcePlate plate = MakePlate(2);
  plate.origin_P = Eigen::Vector3d(0.002, -0.001, -0.041);
  plate.to_si = {1, 1, 1, 1e-3, 1e-3, 1e-3};  // N and N·mm, as labs record them
  Truth truth;
  Eigen::Vector3d F, M;
  PlateReading(plate, truth, plate.origin_P, F, M);
  Eigen::MatrixXd analog(6, 1);
  analog << F, M * 1e3;
  ExpectRecovered(plate, analog, truth, 1e-9);
}

TEST(C3dPlates, Type4AppliesTheCalibrationMatrix) {
  ForcePlate plate = MakePlate(4);
  plate.origin_P = Eigen::Vector3d(0.0, 0.0, -0.04);
  plate.to_si.assign(6, 1.0);
  plate.cal_moment_to_si = 1e-3;
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Identity() * 2.0;
  C(0, 1) = 0.05, C(2, 3) = 0.3, C(4, 0) = 4.0, C(5, 5) = 700.0, C(3, 3) = 740.0;
  plate.cal_matrix = C;
  Truth truth;
  Eigen::Vector3d F, M;
  PlateReading(plate, truth, plate.origin_P, F, M);
  Eigen::Matrix<double, 6, 1> out;
  out << F, M * 1e3;  // the matrix gives N and N·mm
  Eigen::MatrixXd analog = C.inverse() * out;  // what the amplifiers recorded
  ExpectRecovered(plate, analog, truth, 1e-9);
}

TEST(C3dPlates, Type1GivesTheCopAndFreeMomentDirectly) {
  ForcePlate plate = MakePlate(1);
  plate.to_si = {1, 1, 1, 1e-3, 1e-3, 1e-3};
  Truth truth;
  const Eigen::Matrix3d R = PlateRotation(plate.corners_W);
  const Eigen::Vector3d cop_P = R.transpose() * (truth.p_W - plate.corners_W.rowwise().mean());
  const Eigen::Vector3d F = R.transpose() * truth.G_W;
  const double tz = (R.transpose() * Eigen::Vector3d(0, 0, truth.tau)).z();
  Eigen::MatrixXd analog(6, 1);
  analog << F, cop_P.x() * 1e3, cop_P.y() * 1e3, tz * 1e3;
  ExpectRecovered(plate, analog, truth, 1e-9);
}

TEST(C3dPlates, Type3KistlerSensorsSumToTheWrench) {
  // Four 3-axis sensors at (±a, ±b) in the plate's sensor plane, the surface az0 above it (z down:
  // az0 < 0). The truth is built from the sensors' forces, by summing point forces, not by
  // Kistler's formulas.
  ForcePlate plate = MakePlate(3);
  const double a = 0.12, b = 0.2, az0 = -0.045;
  plate.origin_P = Eigen::Vector3d(a, b, az0);
  plate.to_si.assign(8, 1.0);
  const Eigen::Vector3d sensor[4] = {{a, b, 0}, {-a, b, 0}, {-a, -b, 0}, {a, -b, 0}};
  const double fz[4] = {-150, -170, -160, -140};
  const double fx12 = 6, fx34 = -2, fy14 = 5, fy23 = 9;
  Eigen::Vector3d f[4] = {{fx12 / 2, fy14 / 2, fz[0]}, {fx12 / 2, fy23 / 2, fz[1]}, {fx34 / 2, fy23 / 2, fz[2]}, {fx34 / 2, fy14 / 2, fz[3]}};
  Eigen::Vector3d F_P = Eigen::Vector3d::Zero(), M_c = Eigen::Vector3d::Zero();
  const Eigen::Vector3d surface(0, 0, az0);
  for (int i = 0; i < 4; ++i) F_P += f[i], M_c += (sensor[i] - surface).cross(f[i]);
  Eigen::MatrixXd analog(8, 1);
  analog << fx12, fx34, fy14, fy23, fz[0], fz[1], fz[2], fz[3];
  Eigen::Vector3d F, M;
  PlateWrenchAtCentre(plate, analog.data(), F, M);
  EXPECT_LT((F - F_P).norm(), 1e-12);
  EXPECT_LT((M - M_c).norm(), 1e-12) << M.transpose() << " vs " << M_c.transpose();
  // And the CoP in the lab: the point on the surface where the moment has no horizontal part.
  const PlateSeries s = ComputePlateSeries(plate, analog, 10.0);
  const Eigen::Matrix3d R = PlateRotation(plate.corners_W);
  const Eigen::Vector3d cop_P(-M_c.y() / F_P.z(), M_c.x() / F_P.z(), 0);
  EXPECT_LT((s.cop_W.col(0) - (R * cop_P + plate.corners_W.rowwise().mean())).norm(), 1e-12);
  EXPECT_NEAR(s.force_W(2, 0), 620.0, 1e-9);  // z down in the plate: the reaction is +z in the lab
}

TEST(C3dPlates, CopIsMaskedBelowTheForceThresholdButTheWrenchIsKept) {
  ForcePlate plate = MakePlate(2);
  plate.to_si = {1, 1, 1, 1e-3, 1e-3, 1e-3};
  Eigen::MatrixXd analog(6, 2);
  analog.col(0) << 0.1, 0.2, -4.0, 30.0, 10.0, 0.0;  // 4 N: a foot hovering, noise
  analog.col(1) << 0.0, 0.0, -500.0, 0.0, 0.0, 0.0;  // at the centre
  const PlateSeries s = ComputePlateSeries(plate, analog, 10.0);
  EXPECT_EQ(s.cop_masked, 1u);
  EXPECT_TRUE(std::isnan(s.cop_W(0, 0)) && std::isnan(s.free_moment_W(2, 0)));
  EXPECT_TRUE(s.force_W.col(0).allFinite() && s.moment_W.col(0).allFinite());
  EXPECT_LT((s.cop_W.col(1) - Eigen::Vector3d(1.0, 0.5, 0.0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(s.peak_fz_W, 500.0);
}

}  // namespace
}  // namespace zmpkit::io::c3d
