#include "zmpkit/analysis/analysis_switches.h"

namespace zmpkit {

AnalysisOptions ResolveAnalysisOptions(AnalysisOptions resolved, const AnalysisSwitches& s) {
  resolved.derivatives.lowpass.enabled = !s.no_lowpass;
  // A cut-off given by the user is taken as given; the default scales with the rate.
  resolved.derivatives.lowpass_scales_with_rate = !s.lowpass_given;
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
