#pragma once
/// @file
/// The analysis of one trial: both ZMPs (reference from motion, actual from the feet), contact,
/// phases, support polygons and margins, spike flags, and the comparisons. `Analyze` is the one
/// entry point; renderers, the CLI and reports read the ZmpAnalysis it returns.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/analysis/actual_zmp.h"
#include "zmpkit/analysis/balance.h"
#include "zmpkit/analysis/contact.h"
#include "zmpkit/analysis/differentiation.h"
#include "zmpkit/analysis/logged_links.h"
#include "zmpkit/analysis/metrics.h"
#include "zmpkit/analysis/motion.h"
#include "zmpkit/analysis/phases.h"
#include "zmpkit/analysis/polygon.h"
#include "zmpkit/analysis/reference_zmp.h"
#include "zmpkit/analysis/residual_analysis.h"
#include "zmpkit/analysis/spikes.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"

namespace zmpkit {

/// Every setting that shapes the numbers; all of them travel with the outputs.
struct AnalysisOptions {
  /// Smoothing of the motion before differentiation (zero-phase Butterworth) and the derivatives
  /// (Savitzky-Golay); defaults in differentiation.h (25 Hz, a cubic over 0.03 s).
  DerivativeOptions derivatives;
  /// Zero-phase smoothing of the foot wrenches before the CoP (off by default: the CoP is
  /// computed from the wrench as logged).
  ButterworthOptions wrench_lowpass{false, 20.0, 2};
  ContactOptions contact;
  SpikeOptions spikes;
  /// Eq.6's constant CoM height [m]; NaN: the trial's mean CoM height above the ZMP plane.
  double h_ref_m{std::numeric_limits<double>::quiet_NaN()};
  /// The ZMP plane's height in world [m]; NaN: the trial's setting (the floor, z = 0, by default).
  double plane_z_m{std::numeric_limits<double>::quiet_NaN()};
  /// The capture point's height (auto or a constant h_ref) and the XCoM's pendulum length (balance.h).
  BalanceOptions balance;
  /// The reference ZMP is undefined below this fraction of m·g of vertical force.
  double min_vertical_force_ratio{0.05};
  /// Add back the weight of the mass below each foot sensor (hrpsys RemoveForceSensorLinkOffset).
  bool compensate_mass_below_sensor{true};
  /// Force thresholds [N] of the sensitivity sweep.
  std::vector<double> sweep_thresholds_N{2, 5, 10, 15, 20, 30, 40, 50, 75, 100};
  /// The lag search range for cross-correlation [s].
  double max_lag_s{0.3};
  /// A logged link origin passes its sanity check when its RMS distance from the model's kinematics
  /// is at most this [m]: more is a model and a log that disagree (a link length, a joint's offset
  /// or sign, the base pose), far above what encoder rounding gives (docs/analysis.md).
  double max_logged_link_rms_m{0.01};
  /// The sanity checks of real-data trouble (docs/analysis.md, "Sanity checks"): the largest
  /// smoothed CoM acceleration a walk has, in g (more: a base pose that jumps);
  double max_com_acceleration_g{3.0};
  /// the largest share of the stance time the full reference ZMP may lie outside the support
  /// polygon by more than spikes.max_outside_sole_m;
  double max_reference_outside_share{0.2};
  /// the largest median distance of a loaded sole's origin from the ZMP plane [m].
  double max_sole_plane_distance_m{0.02};
};

/// "" or the first setting that is wrong, with its value and what is allowed.
std::string CheckAnalysisOptions(const AnalysisOptions& options, double dt);

/// A named 2-D ZMP-like series in the ZMP plane, with what it is.
struct NamedZmp {
  std::string name;         ///< "zmp_eq4", "cop_exact:lfsensor", ...
  std::string description;  ///< "multi-body ZMP, point masses (Eq.4), smoothed"
  const ZmpSeries* series{nullptr};
};

struct FootAnalysis {
  FootGeometry geometry;
  FootCop cop;
  std::vector<double> fz;        ///< the vertical force in world [N] (compensated when asked)
  ContactDetection contact;
  std::vector<ContactEvent> events;
  /// The sole's polygon in world per sample (empty when the foot has no sole or is unknown).
  PolygonSeries sole_W;
  /// The exact CoP's signed distance to the sole per sample [m] (positive inside; NaN where the
  /// CoP is masked or unknown, or the foot has no sole): what the outside-sole flags and the sensor
  /// frame check read.
  std::vector<double> cop_exact_sole_margin;
};

/// One comparison of two series, per axis and in the plane, overall and per phase.
struct Comparison {
  std::string a, b;          ///< series names
  std::string scope;         ///< "all", or a phase name
  ErrorStats x, y, planar;
  LagEstimate lag_x, lag_y;  ///< only for scope "all"
};

struct SanityCheck {
  std::string name;     ///< "vertical_force_balance", "stance_force_sign", ...
  bool passed{true};
  double value{0.0};
  std::string detail;
};

/// A cut-off chosen by residual analysis (--lowpass-hz auto), per group of signals sharing a filter:
/// "joints", "base_position", "base_angles" (analysis/auto_cutoffs.h says why these groups).
struct CutoffChoice {
  std::string group;
  ResidualAnalysis result;  ///< the analysis (found or not, and why not)
  double used_hz{0.0};      ///< the cut-off the group's filter used (the base's: the higher of its two)
};

struct ZmpAnalysis {
  std::string trial_name;
  AnalysisOptions options;
  std::vector<double> t;
  double dt{0.0};
  double plane_z{0.0};
  double gravity{0.0};
  int savitzky_golay_window_samples{0};
  /// What the rate changed in the settings (ScaledToRate), as said to the user.
  std::vector<std::string> setting_notes;
  /// The cut-offs --lowpass-hz auto chose (empty without it).
  std::vector<CutoffChoice> cutoff_choices;
  TrialMotion motion;
  ReferenceZmps reference;
  /// The trial's logged link positions against the kinematics, and Eq.4 from them when every
  /// massive link is logged (empty when the trial logs none).
  LoggedLinks logged_links;
  /// The capture point, XCoM and CMP, their margins' summaries per phase and step (balance.h); the
  /// points are in ZmpSeriesIndex as "dcm", "xcom", "cmp" (and "_raw"), "cmp_actual".
  BalanceSeries balance;
  std::vector<FootAnalysis> feet;  ///< left first
  NetZmp actual;
  std::vector<Phase> phase;        ///< per sample (flight when the feet are unknown)
  std::vector<PhaseInterval> phases;
  std::vector<Step> steps;
  PolygonSeries support_W;         ///< the support polygon per sample (empty in flight)
  /// Signed distance to the support polygon's edge (positive inside) of each series named here.
  std::vector<std::pair<std::string, std::vector<double>>> margins;
  std::vector<Flag> flags;
  std::vector<std::vector<ThresholdSweepRow>> sweep;  ///< per foot
  std::vector<Comparison> comparisons;
  std::vector<SanityCheck> sanity;
  /// Optional series from the trial on the analysis's terms, NaN where absent.
  ZmpSeries planned_zmp;
  ZmpSeries true_cop;
  bool has_planned_zmp{false};
  bool has_true_cop{false};

  /// Every ZMP-like series by name (the outputs' and the renderers' index).
  std::vector<NamedZmp> ZmpSeriesIndex() const;
  const ZmpSeries* FindZmp(std::string_view name) const;
};

/// Analyses a trial. Errors (no model, no uniform time base, bad options) go to `sink` with
/// `path` and give nullopt; notes say what was skipped (no foot sensors, no planned ZMP).
std::optional<ZmpAnalysis> Analyze(const Trial& trial, const AnalysisOptions& options, DiagnosticSink& sink,
                                   const std::string& path);

}  // namespace zmpkit
