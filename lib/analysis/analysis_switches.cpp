#include "zmpkit/analysis/analysis_switches.h"

namespace zmpkit {

AnalysisOptions ResolveAnalysisOptions(AnalysisOptions resolved, const AnalysisSwitches& s) {
  resolved.derivatives.lowpass.enabled = !s.no_lowpass;
  // A cut-off given by the user is taken as given; the default scales with the rate.
  resolved.derivatives.lowpass_scales_with_rate = !s.lowpass_given && !s.lowpass_auto;
  resolved.derivatives.lowpass_auto = s.lowpass_auto && !s.no_lowpass;
  // The base follows the motion's auto unless it has a cut-off of its own (or none).
  resolved.derivatives.base_lowpass_auto =
      s.base_lowpass_auto || (resolved.derivatives.lowpass_auto && !(s.base_lowpass_hz > 0.0) && !s.no_base_lowpass);
  if (s.base_lowpass_hz > 0.0) {
    resolved.derivatives.base_lowpass = ButterworthOptions{true, s.base_lowpass_hz, resolved.derivatives.lowpass.order};
  } else if (s.no_base_lowpass) {
    resolved.derivatives.base_lowpass = ButterworthOptions{false, resolved.derivatives.lowpass.cutoff_hz, 2};
  }
  resolved.derivatives.savitzky_golay.enabled = !s.no_savitzky_golay;
  resolved.compensate_mass_below_sensor = !s.no_mass_compensation;
  if (s.wrench_lowpass_hz > 0.0) {
    resolved.wrench_lowpass.enabled = true;
    resolved.wrench_lowpass.cutoff_hz = s.wrench_lowpass_hz;
  }
  return resolved;
}

}  // namespace zmpkit
