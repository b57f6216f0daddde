#pragma once
/// @file
/// What the analysis makes of a trial's logged link positions (Role::kLinkPosition, p_WL of the
/// link named by the channel's qualifier): a check of each against the model's kinematics over the
/// logged joints and base, and, when every massive link is logged, the multi-body ZMP (Eq.4) with
/// the links' CoMs taken from the logged origins instead of the kinematics.
///
/// A log gives link origins, not orientations: each link's CoM is its logged origin plus its CoM
/// offset turned by the orientation the kinematics give, p_WLcom = p_WL(logged) + R_WL c_L. The
/// kinematics here are the scalar ones of lib/model (CalcForwardKinematics), sample by sample:
/// slower than the analysis's four-lane pass, and run only when a trial has link_position channels.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "zmpkit/analysis/differentiation.h"
#include "zmpkit/analysis/motion.h"
#include "zmpkit/analysis/reference_zmp.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"

namespace zmpkit {

/// One logged link origin against the model's forward kinematics of that link.
/// compared + skipped is the trial's sample count.
struct LoggedLinkCheck {
  std::string link;            ///< the channel's qualifier, a link of the model
  std::size_t compared{0};     ///< samples where the logged origin and the motion are both known
  std::size_t skipped{0};      ///< samples with a masked logged value or unknown motion
  double rms_m{std::numeric_limits<double>::quiet_NaN()};  ///< RMS of |p_WL(logged) − p_WL(kinematics)| [m]
  double max_m{std::numeric_limits<double>::quiet_NaN()};  ///< the largest distance [m]
  double max_time_s{std::numeric_limits<double>::quiet_NaN()};  ///< when it was largest [s]
};

struct LoggedLinks {
  /// One per link_position channel naming a link of the model, in the trial's channel order.
  std::vector<LoggedLinkCheck> checks;
  /// The qualifiers of the link_position channels skipped, each with a warning: naming no link of
  /// the model, or without three components.
  std::vector<std::string> skipped_channels;
  /// The model's links with mass > 0 and no logged position, in model order. When any is
  /// missing, Eq.4 comes from the kinematics alone and `eq4`, `eq4_raw` stay empty.
  std::vector<std::string> unlogged_massive_links;
  /// Eq.4 (MultiBodyZmp, no spin) over the massive links' CoMs from their logged origins: `eq4`
  /// from the CoMs smoothed and differentiated twice by the trial's Differentiator, as the
  /// kinematics' path treats the whole-body CoM; `eq4_raw` from central second differences of the
  /// unsmoothed CoMs. NaN (and counted) where a position or the motion is unknown or the vertical
  /// force Σ m_i (z̈_i + g) is below the reference ZMPs' minimum.
  bool has_eq4{false};
  ZmpSeries eq4, eq4_raw;
};

/// The checks and, when every massive link is logged, Eq.4 from the logged origins. A channel
/// naming a link the model does not have is a warning to `sink` (naming the channel and the link);
/// a note says what was done with the logged positions. Returns an empty LoggedLinks without any
/// kinematics when the trial has no link_position channel.
/// @pre `motion` is ComputeTrialMotion's for this trial (so the trial has a model, its joints are
///      mapped and its base channels exist), and `differentiator` the one it used.
LoggedLinks AnalyzeLoggedLinks(const Trial& trial, const TrialMotion& motion, const Differentiator& differentiator,
                               const ReferenceZmpOptions& options, DiagnosticSink& sink, const std::string& path);

}  // namespace zmpkit
