#pragma once
// Force platforms (FORCE_PLATFORM group) and the wrench each one measures, put in the lab frame
// (formats.md §6.4; the c3d.org manual; ezc3d's and BTK's readings of it):
//   TYPE 1: Fx Fy Fz, CoP x y (plate frame, from the surface centre), Tz;
//   TYPE 2: Fx Fy Fz Mx My Mz about the transducer origin;
//   TYPE 3: Kistler's 8 channels fx12 fx34 fy14 fy23 fz1..fz4, ORIGIN = (a, b, az0);
//   TYPE 4: as TYPE 2 after the 6x6 CAL_MATRIX.
// The plate frame comes from CORNERS (x = c1 - c2, y = c1 - c4, z = x × y, re-orthogonalised),
// its origin at the corners' mean (the surface centre); ORIGIN is the vector from the transducer
// origin to that centre in plate coordinates, its sign turned so that z <= 0.
// The plate's calibrated channels, turned into the lab frame, are the ground reaction on the subject
// (+z up when standing on it), as BTK's GroundReactionWrenchFilter and ezc3d take them: kept as they
// are, not negated. The importer warns when a plate's largest vertical force points down.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/c3d/c3d_file.h"

namespace zmpkit::io::c3d {

struct ForcePlate {
  int number{1};                               ///< 1-based, as FORCE_PLATFORM lists it
  int type{2};
  Eigen::Matrix<double, 3, 4> corners_W;       ///< [m] in the (Z-up) lab frame
  Eigen::Vector3d origin_P{0, 0, 0};           ///< [m] in plate coordinates (TYPE 3: a, b, az0)
  std::vector<std::size_t> channels;           ///< 0-based analog rows, 6 (8 for TYPE 3)
  std::vector<double> to_si;                   ///< per channel: file unit -> N, N·m or m
  Eigen::Matrix<double, 6, 6> cal_matrix = Eigen::Matrix<double, 6, 6>::Identity();  ///< TYPE 4
  double cal_moment_to_si{1e-3};               ///< TYPE 4: the CAL_MATRIX's moment rows -> N·m
};

/// The plates of FORCE_PLATFORM; `length_to_m` converts CORNERS and ORIGIN, `R_lab` turns the
/// file's lab axes into zmpkit's Z-up ones. Unusable plates are left out with a warning; notes
/// say what was repaired (ORIGIN's sign). Throws ParseError for parameters of the wrong size.
std::vector<ForcePlate> ReadForcePlates(const C3dFile& file, double length_to_m, const Eigen::Matrix3d& R_lab,
                                        std::vector<std::string>& notes, std::vector<std::string>& warnings);

/// A plate's samples in the lab frame, on the analog time base (one column per sample).
struct PlateSeries {
  Eigen::Matrix3Xd force_W;        ///< the ground reaction on the subject [N]
  Eigen::Matrix3Xd moment_W;       ///< on the subject about the lab origin [N·m]
  Eigen::Matrix3Xd cop_W;          ///< [m]; NaN where |Fz| (plate normal) < min_force
  Eigen::Matrix3Xd free_moment_W;  ///< on the subject about the CoP, along the plate normal [N·m]; NaN with the CoP
  std::size_t cop_masked{0};
  double peak_fz_W{0.0};           ///< the lab-vertical force of largest magnitude, with its sign [N]
};

/// Rotation plate -> lab from the corners (columns: plate x, y, z in the lab).
Eigen::Matrix3d PlateRotation(const Eigen::Matrix<double, 3, 4>& corners_W);

/// The force F_P [N] and the moment about the surface centre M_P [N·m], plate frame, from one
/// sample of the plate's channels (`values`, file units, in the plate's channel order).
void PlateWrenchAtCentre(const ForcePlate& plate, const double* values, Eigen::Vector3d& F_P, Eigen::Vector3d& M_P);

/// Every sample of `analog` (rows = channels) for one plate.
PlateSeries ComputePlateSeries(const ForcePlate& plate, const Eigen::MatrixXd& analog, double min_force_n);

}  // namespace zmpkit::io::c3d
