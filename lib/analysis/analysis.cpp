#include "zmpkit/analysis/analysis.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/auto_cutoffs.h"
#include "analysis/comparisons.h"
#include "analysis/support.h"
#include "zmpkit/analysis/wrench_frame.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A trial's 3-component world point channel (planned ZMP, true CoP) as a 2-D series.
ZmpSeries PointChannel(const Channel& channel) {
  const std::size_t n = channel.series.size();
  ZmpSeries s;
  s.p.setConstant(2, static_cast<Eigen::Index>(n), kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = channel.series.value(0, k);
    const double y = channel.series.components() > 1 ? channel.series.value(1, k) : kNaN;
    if (std::isfinite(x) && std::isfinite(y)) {
      s.p(0, static_cast<Eigen::Index>(k)) = x;
      s.p(1, static_cast<Eigen::Index>(k)) = y;
    } else {
      ++s.undefined;
    }
  }
  return s;
}

// A wrench channel as the CoP reads it: the logged one, or when the options ask for smoothing or
// the sensor reads the opposite wrench (Sensor::wrench_sign = -1, iDynTree's parent_to_child), a
// zero-phase low-passed and/or negated copy made in `made`.
const Channel& WrenchChannel(const Channel& logged, const std::vector<SecondOrderSection>& lowpass, double sign,
                             Channel& made) {
  if (lowpass.empty() && sign == 1.0) return logged;
  const std::size_t n = logged.series.size();
  Eigen::MatrixXd values(logged.series.components(), n);
  std::vector<double> row(n), smooth(n);
  for (std::size_t c = 0; c < logged.series.components(); ++c) {
    for (std::size_t k = 0; k < n; ++k) row[k] = logged.series.value(c, k);
    if (!lowpass.empty()) FiltFilt(lowpass, row, smooth);
    const std::vector<double>& source = lowpass.empty() ? row : smooth;
    for (std::size_t k = 0; k < n; ++k) values(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(k)) = sign * source[k];
  }
  made = Channel{logged.key, logged.frame, logged.source, Series::FromValues(logged.series.component_names(), std::move(values))};
  return made;
}

// Warns of the feet whose side is a guess, and of two feet on one side (FindFeet decides them).
void ReportFootSides(const Trial& trial, const std::vector<FootGeometry>& feet, DiagnosticSink& sink, const std::string& path) {
  // A wrench channel that makes no foot is said so, not dropped without a word.
  for (const Channel& channel : trial.channels()) {
    if (channel.key.role != Role::kFootForce && channel.key.role != Role::kFootMoment) continue;
    const bool used = std::any_of(feet.begin(), feet.end(), [&](const FootGeometry& f) { return f.sensor == channel.key.qualifier; });
    if (used) continue;
    const bool has_sensor = std::any_of(trial.model()->sensors.begin(), trial.model()->sensors.end(), [&](const Sensor& s) {
      return s.name == channel.key.qualifier && s.type == Sensor::Type::kForceTorque;
    });
    sink.Warning(path, 0, 0, fmt::format("{}:{} is not used: {}", ToString(channel.key.role), channel.key.qualifier,
                                         has_sensor ? "its force or moment is missing"
                                                    : "the model has no force/torque sensor of that name"));
  }
  for (const FootGeometry& foot : feet) {
    if (foot.side_guessed) {
      sink.Warning(path, 0, 0, fmt::format("the side of foot {} is a guess, {} from the {}: no manifest 'side:' and no "
                                           "left/right in its sensor's, sole's or link's name (a base frame with x "
                                           "backward swaps the feet); give 'side: left|right' on the sensor in the "
                                           "manifest",
                                           foot.sensor, foot.side, foot.side_source));
    }
  }
  for (std::size_t i = 0; i < feet.size(); ++i) {
    for (std::size_t j = i + 1; j < feet.size(); ++j) {
      if (feet[i].side == feet[j].side) {
        sink.Warning(path, 0, 0, fmt::format("feet {} ({}) and {} ({}) are both {}: the phases take the first",
                                             feet[i].sensor, feet[i].side_source, feet[j].sensor, feet[j].side_source,
                                             feet[i].side));
      }
    }
  }
}

// A sanity check per logged link origin, after the sensors' (which keep their places: the force
// balance first): a model and a log that disagree put the logged origin away from the kinematics'.
void AddLoggedLinkChecks(ZmpAnalysis& a) {
  const double tolerance = a.options.max_logged_link_rms_m;
  for (const LoggedLinkCheck& check : a.logged_links.checks) {
    a.sanity.push_back(
        {"logged_link_position:" + check.link, check.compared > 0 && check.rms_m <= tolerance, check.rms_m,
         fmt::format("RMS distance [m] of the logged origin of {} from the model's kinematics over {} samples ({} "
                     "skipped; largest {:.3g} m); expected ≤ {} m (more: a link length, a joint's offset or sign, or "
                     "the base pose differs between the model and the log)",
                     check.link, check.compared, check.skipped, check.max_m, tolerance)});
  }
}

}  // namespace

std::string CheckAnalysisOptions(const AnalysisOptions& options, double dt) {
  std::string problem = CheckDerivativeOptions(options.derivatives, dt);
  if (!problem.empty()) return problem;
  if (options.wrench_lowpass.enabled) {
    problem = CheckButterworth(options.wrench_lowpass, 1.0 / dt);
    if (!problem.empty()) return "wrench smoothing: " + problem;
  }
  problem = CheckContactOptions(options.contact);
  if (!problem.empty()) return problem;
  if (!(options.spikes.max_speed_mps > 0.0)) {
    return fmt::format("a jump speed of {} m/s is not positive", options.spikes.max_speed_mps);
  }
  if (!(options.spikes.max_outside_sole_m >= 0.0)) {
    return fmt::format("an outside-sole tolerance of {} m is not zero or positive", options.spikes.max_outside_sole_m);
  }
  if (!std::isnan(options.h_ref_m) && !(options.h_ref_m > 0.0 && std::isfinite(options.h_ref_m))) {
    return fmt::format("h_ref = {} m is not a positive height", options.h_ref_m);
  }
  problem = CheckBalanceOptions(options.balance);
  if (!problem.empty()) return problem;
  if (!std::isnan(options.plane_z_m) && !std::isfinite(options.plane_z_m)) {
    return fmt::format("the ZMP plane height {} m is not finite", options.plane_z_m);
  }
  if (!(options.min_vertical_force_ratio >= 0.0 && options.min_vertical_force_ratio < 1.0)) {
    return fmt::format("a minimum vertical force ratio of {} is not in [0, 1)", options.min_vertical_force_ratio);
  }
  for (double threshold : options.sweep_thresholds_N) {
    if (!std::isfinite(threshold)) return "a sweep threshold is not finite";
  }
  if (!(options.max_lag_s >= 0.0 && std::isfinite(options.max_lag_s))) {
    return fmt::format("a lag range of {} s is not zero or positive", options.max_lag_s);
  }
  if (!(options.max_com_acceleration_g > 0.0 && std::isfinite(options.max_com_acceleration_g))) {
    return fmt::format("a largest CoM acceleration of {} g is not positive", options.max_com_acceleration_g);
  }
  if (!(options.max_reference_outside_share >= 0.0 && options.max_reference_outside_share <= 1.0)) {
    return fmt::format("a share of {} of the stance time is not in [0, 1]", options.max_reference_outside_share);
  }
  if (!(options.max_sole_plane_distance_m >= 0.0 && std::isfinite(options.max_sole_plane_distance_m))) {
    return fmt::format("a sole-to-plane distance of {} m is not zero or positive", options.max_sole_plane_distance_m);
  }
  if (!(options.max_logged_link_rms_m >= 0.0 && std::isfinite(options.max_logged_link_rms_m))) {
    return fmt::format("a logged link tolerance of {} m is not zero or positive", options.max_logged_link_rms_m);
  }
  return {};
}

std::vector<NamedZmp> ZmpAnalysis::ZmpSeriesIndex() const {
  std::vector<NamedZmp> index = {
      {"zmp_eq4", "multi-body ZMP of point masses (Eq.4), smoothed", &reference.eq4},
      {"zmp_eq4_raw", "multi-body ZMP of point masses (Eq.4), raw finite differences", &reference.eq4_raw},
      {"zmp_full", "full multi-body ZMP (Eq.4 + links' spin rate), smoothed", &reference.full},
      {"zmp_full_raw", "full multi-body ZMP, raw finite differences", &reference.full_raw},
      {"zmp_eq5", "whole-body CoM ZMP (Eq.5), smoothed", &reference.eq5},
      {"zmp_eq5_raw", "whole-body CoM ZMP (Eq.5), raw", &reference.eq5_raw},
      {"zmp_eq6", "cart-table pseudo ZMP (Eq.6), smoothed", &reference.eq6},
      {"zmp_eq6_raw", "cart-table pseudo ZMP (Eq.6), raw", &reference.eq6_raw},
  };
  // Only when every massive link's position is logged: the outputs of other trials stay as they were.
  if (logged_links.has_eq4) {
    index.push_back({"zmp_eq4_logged", "Eq.4 from the logged link origins, smoothed", &logged_links.eq4});
    index.push_back({"zmp_eq4_logged_raw", "Eq.4 from the logged link origins, raw finite differences",
                     &logged_links.eq4_raw});
  }
  if (!feet.empty()) {
    index.push_back({"zmp_actual", "actual ZMP of the feet in contact, exact CoPs", &actual.exact});
    index.push_back({"zmp_actual_eq8", "actual ZMP of the feet in contact, Eq.8 CoPs", &actual.eq8});
    index.push_back({"zmp_actual_unmasked", "actual ZMP of every foot, whatever its force", &actual.exact_unmasked});
  }
  for (const FootAnalysis& foot : feet) {
    const std::string& s = foot.geometry.sensor;
    index.push_back({"cop_exact:" + s, "exact CoP of " + s + " in contact", &foot.cop.exact});
    index.push_back({"cop_eq8:" + s, "Eq.8 CoP of " + s + " in contact", &foot.cop.eq8});
    index.push_back({"cop_eq8_unmasked:" + s, "Eq.8 CoP of " + s + " at every sample", &foot.cop.eq8_unmasked});
    index.push_back({"cop_exact_unmasked:" + s, "exact CoP of " + s + " at every sample", &foot.cop.exact_unmasked});
  }
  if (has_planned_zmp) index.push_back({"planned_zmp", "the trial's planned ZMP", &planned_zmp});
  if (has_true_cop) index.push_back({"true_cop", "the simulator's true CoP of both feet", &true_cop});
  // The balance points on the plane (balance.h), last so the earlier columns keep their places:
  // the capture point, Hof's XCoM, the CMP.
  index.push_back({"dcm", "instantaneous capture point (DCM) c + ċ/ω, smoothed", &balance.dcm});
  index.push_back({"dcm_raw", "instantaneous capture point (DCM), raw finite differences", &balance.dcm_raw});
  index.push_back({"xcom", "Hof's extrapolated CoM c + ċ/ω0, smoothed", &balance.xcom});
  index.push_back({"xcom_raw", "Hof's extrapolated CoM, raw finite differences", &balance.xcom_raw});
  index.push_back({"cmp", "centroidal moment pivot from the motion, smoothed", &balance.cmp});
  index.push_back({"cmp_raw", "centroidal moment pivot from the motion, raw finite differences", &balance.cmp_raw});
  if (!feet.empty()) {
    index.push_back({"cmp_actual", "centroidal moment pivot of the feet's measured force", &balance.cmp_actual});
  }
  return index;
}

const ZmpSeries* ZmpAnalysis::FindZmp(std::string_view name) const {
  for (const NamedZmp& named : ZmpSeriesIndex()) {
    if (named.name == name) return named.series;
  }
  return nullptr;
}

std::optional<ZmpAnalysis> Analyze(const Trial& trial, const AnalysisOptions& options, DiagnosticSink& sink,
                                   const std::string& path) {
  std::optional<double> dt = UniformStep(trial.time(), sink, path);
  if (!dt) return std::nullopt;
  const std::string problem = CheckAnalysisOptions(options, *dt);
  if (!problem.empty()) {
    sink.Error(path, 0, 0, problem);
    return std::nullopt;
  }
  ZmpAnalysis a;
  a.trial_name = trial.name();
  a.options = options;
  // The settings as they apply at this rate (a default cut-off held under Nyquist), said in notes.
  a.options.derivatives = ScaledToRate(options.derivatives, *dt, &a.setting_notes);
  // --lowpass-hz auto: the cut-offs from the data (Winter's residual analysis), each said in a note.
  a.cutoff_choices = ChooseCutoffs(trial, *dt, a.options.derivatives);
  for (const CutoffChoice& c : a.cutoff_choices) {
    const ResidualAnalysis& r = c.result;
    a.setting_notes.push_back(
        r.found ? fmt::format("residual analysis ({}, {} signals): cut-off {:.3g} Hz where the residual meets the "
                              "noise RMS {:.3g} of the {:g}-{:g} Hz tail's line{}",
                              c.group, r.signals, r.cutoff_hz, r.noise_rms, r.tail_low_hz, r.tail_high_hz,
                              c.used_hz != r.cutoff_hz ? fmt::format("; the base's filter uses {:.3g} Hz, the higher of "
                                                                     "its position's and angles'", c.used_hz)
                                                       : std::string())
                : fmt::format("residual analysis ({}, {} signals) found no cut-off: {}; {:g} Hz used", c.group,
                              r.signals, r.problem, c.used_hz));
  }
  a.t = trial.time().t;
  a.dt = *dt;
  a.gravity = trial.settings().gravity;
  a.plane_z = std::isnan(options.plane_z_m) ? trial.settings().zmp_plane_height : options.plane_z_m;
  const std::size_t n = trial.size();

  const Differentiator differentiator(a.options.derivatives, a.dt);
  a.savitzky_golay_window_samples = differentiator.window_samples();
  // The base pose's rates with their own smoothing, when it has one.
  std::optional<Differentiator> base_differentiator;
  if (a.options.derivatives.base_lowpass) {
    DerivativeOptions base_options = a.options.derivatives;
    base_options.lowpass = *a.options.derivatives.base_lowpass;
    base_options.base_lowpass.reset();
    base_differentiator.emplace(base_options, a.dt);
  }
  std::optional<TrialMotion> motion = ComputeTrialMotion(
      trial, differentiator, sink, path, base_differentiator ? &*base_differentiator : nullptr,
      a.options.derivatives.source);
  if (!motion) return std::nullopt;
  a.motion = std::move(*motion);
  // Which velocities were logged and which differentiated, and how the logged ones compare.
  for (const std::string& note : a.motion.derivative_notes) sink.Note(path, 0, 0, note);
  for (const DerivativeChoice& c : a.motion.derivative_choices) {
    if (!c.logged) continue;
    sink.Note(path, 0, 0,
              fmt::format("{}: {} (--derivatives {}); against the differentiated ones: RMS difference {:.3g} (their "
                          "RMS {:.3g}), lag {}",
                          c.quantity, c.source, ToString(a.options.derivatives.source), c.rms_difference,
                          c.rms_differentiated,
                          std::isfinite(c.lag_s) ? fmt::format("{:.4g} s ({:.1f} samples)", c.lag_s, c.lag_s / a.dt)
                                                 : std::string("not found")));
    if (c.masked_samples > 0) {
      sink.Warning(path, 0, 0, fmt::format("{}: {} samples have a masked logged value: what needs them (the momenta, "
                                           "the CoM's velocity) is NaN there, not differentiated instead",
                                           c.quantity, c.masked_samples));
    }
  }
  if (a.motion.invalid_samples > 0) {
    sink.Warning(path, 0, 0, fmt::format("{} of {} samples have a masked joint or base value: the motion and the "
                                         "reference ZMP are NaN there", a.motion.invalid_samples, n));
  }

  ReferenceZmpOptions reference_options;
  reference_options.gravity = a.gravity;
  reference_options.plane_z = a.plane_z;
  reference_options.h_ref_m = options.h_ref_m;
  reference_options.min_vertical_force_ratio = options.min_vertical_force_ratio;
  a.reference = ComputeReferenceZmps(a.motion, differentiator, reference_options);
  // Logged link positions: each checked against the kinematics, and Eq.4 from them when every
  // massive link is logged (logged_links.h); a note says which.
  a.logged_links = AnalyzeLoggedLinks(trial, a.motion, differentiator, reference_options, sink, path);

  // The feet: wrench → CoP, contact, events.
  const RobotModel& model = *trial.model();
  std::vector<SecondOrderSection> wrench_lowpass;
  if (options.wrench_lowpass.enabled) {
    wrench_lowpass = DesignButterworthLowPass(options.wrench_lowpass.order, options.wrench_lowpass.cutoff_hz, 1.0 / a.dt);
  }
  ActualZmpOptions actual_options{a.gravity, a.plane_z, options.compensate_mass_below_sensor};
  std::vector<ContactEvent> all_events;
  ReportFootSides(trial, a.motion.feet, sink, path);
  for (std::size_t f = 0; f < a.motion.feet.size(); ++f) {
    FootAnalysis foot;
    foot.geometry = a.motion.feet[f];
    // The wrench in the sensor frame, whatever frame it was logged in (wrench_frame.h).
    const Channel* logged_force = trial.Find(Role::kFootForce, foot.geometry.sensor);
    const Channel* logged_moment = trial.Find(Role::kFootMoment, foot.geometry.sensor);
    std::string frame_problem;
    const std::optional<WrenchFrame> force_frame = ParseWrenchFrame(logged_force->frame, foot.geometry.sensor, frame_problem);
    const std::optional<WrenchFrame> moment_frame = ParseWrenchFrame(logged_moment->frame, foot.geometry.sensor, frame_problem);
    const Sensor& sensor = model.sensors[static_cast<std::size_t>(foot.geometry.sensor_index)];
    if (force_frame && moment_frame && *force_frame != *moment_frame) {
      frame_problem = fmt::format("the force of {} is in the {} but its moment in the {}: give both in one frame",
                            foot.geometry.sensor, Describe(*force_frame), Describe(*moment_frame));
    } else if (force_frame && force_frame->kind == WrenchFrame::Kind::kLink &&
               force_frame->link != model.links[static_cast<std::size_t>(sensor.link)].name) {
      frame_problem = fmt::format("the wrench of {} is in the frame of link {}, but the sensor is on {}: zmpkit takes "
                            "link:<the sensor's own link> only",
                            foot.geometry.sensor, force_frame->link, model.links[static_cast<std::size_t>(sensor.link)].name);
    }
    if (!frame_problem.empty()) {
      sink.Error(path, 0, 0, frame_problem);
      return std::nullopt;
    }
    Channel sensor_force, sensor_moment;
    if (force_frame->kind != WrenchFrame::Kind::kSensor) {
      ExpressWrenchInSensorFrame(*logged_force, *logged_moment, *force_frame, sensor.X_LS, a.motion.foot_motion[f],
                                 sensor_force, sensor_moment);
      sink.Note(path, 0, 0, fmt::format("the wrench of {} was logged in the {}: put into the sensor frame",
                                        foot.geometry.sensor, Describe(*force_frame)));
      logged_force = &sensor_force;
      logged_moment = &sensor_moment;
    }
    Channel smoothed_force, smoothed_moment;
    // The sensor's sign convention (Sensor::wrench_sign) applies to its readings in whichever frame they
    // were logged: a reading is negated as a whole, which commutes with the change of frame above.
    const Channel& force = WrenchChannel(*logged_force, wrench_lowpass, sensor.wrench_sign, smoothed_force);
    const Channel& moment = WrenchChannel(*logged_moment, wrench_lowpass, sensor.wrench_sign, smoothed_moment);
    foot.cop = ComputeFootCop(force, moment, foot.geometry, a.motion.foot_motion[f], actual_options);
    foot.fz.resize(n);
    for (std::size_t k = 0; k < n; ++k) foot.fz[k] = foot.cop.F_W(2, static_cast<Eigen::Index>(k));
    foot.contact = DetectContact(a.t, foot.fz, options.contact);
    MaskFootCop(foot.cop, foot.contact.in_contact);
    foot.events = ContactEvents(a.t, foot.fz, foot.contact, options.contact, f);
    all_events.insert(all_events.end(), foot.events.begin(), foot.events.end());
    foot.sole_W = SolePolygonsInWorld(model, foot.geometry, a.motion.foot_motion[f]);
    if (foot.geometry.sole_index < 0) {
      sink.Note(path, 0, 0, fmt::format("the model has no sole on the link of {}: its support polygon and "
                                        "outside-sole checks are skipped", foot.geometry.sensor));
    }
    a.feet.push_back(std::move(foot));
  }
  if (a.feet.empty()) {
    sink.Note(path, 0, 0, "the trial has no foot force/torque channels matching the model's sensors: the actual ZMP, "
                          "contact, phases and support polygons are skipped");
  }
  // ComputeNetZmp takes the feet's CoPs and contacts side by side: they are moved there and back,
  // not copied (a foot's CoP series are megabytes).
  std::vector<FootCop> cops;
  std::vector<std::vector<std::uint8_t>> contact_flags;
  for (FootAnalysis& foot : a.feet) {
    cops.push_back(std::move(foot.cop));
    contact_flags.push_back(std::move(foot.contact.in_contact));
  }
  a.actual = ComputeNetZmp(cops, a.motion.foot_motion, contact_flags, a.plane_z);
  a.balance = ComputeBalanceSeries(a.reference, a.motion.p_WCom, a.motion.total_mass, options.balance, a.plane_z,
                                   a.gravity, options.min_vertical_force_ratio * a.motion.total_mass * a.gravity,
                                   cops, contact_flags);
  for (std::size_t f = 0; f < a.feet.size(); ++f) {
    a.feet[f].cop = std::move(cops[f]);
    a.feet[f].contact.in_contact = std::move(contact_flags[f]);
  }

  // Phases and steps.
  const std::vector<std::uint8_t> none(n, 0);
  // The first foot of each side (FindFeet puts the left ones first).
  const auto side_contact = [&](bool left_side) -> const std::vector<std::uint8_t>& {
    for (const FootAnalysis& foot : a.feet) {
      if (foot.geometry.left == left_side) return foot.contact.in_contact;
    }
    return none;
  };
  const std::vector<std::uint8_t>& left = side_contact(true);
  const std::vector<std::uint8_t>& right = side_contact(false);
  a.phase = ClassifyPhases(left, right);
  a.phases = PhaseIntervals(a.phase);
  a.steps = FindSteps(all_events);

  if (const Channel* planned = trial.Find(Role::kPlannedZmp)) {
    a.planned_zmp = PointChannel(*planned);
    a.has_planned_zmp = true;
  }
  if (const Channel* truth = trial.Find(Role::kTrueCop, "")) {
    a.true_cop = PointChannel(*truth);
    a.has_true_cop = true;
  }

  const NamedDistances flagged_distances = ComputeSupport(a);
  SummarizeBalance(a.balance, a.support_W, a.margins, a.phase, a.steps, a.t);
  FlagSpikes(a, flagged_distances);
  CompareAll(a, trial);
  AddLoggedLinkChecks(a);
  for (const std::string& note : a.setting_notes) sink.Note(path, 0, 0, note);
  return a;
}

}  // namespace zmpkit
