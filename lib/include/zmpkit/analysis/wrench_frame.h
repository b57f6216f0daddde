#pragma once
/// @file
/// The frames a foot's logged wrench may be expressed in (a force/moment channel's `frame`), and
/// the one place it is put into the sensor frame the CoP reads (docs/formats.md, "Wrench frames"):
///   - the sensor frame (default; `frame:` empty, `sensor` or the sensor's name): F_S, M_S about
///     the sensor's origin;
///   - `link:<name>` with the sensor's own link: F_L, M_L in the link frame about the link's origin;
///   - `world_at_sensor`: world-aligned axes, moment about the sensor's origin (F_W, M_W about p_WS);
///   - `W` or `world`: world axes, moment about the world origin.

#include <optional>
#include <string>
#include <string_view>

#include "zmpkit/analysis/motion.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/core/trial.h"

namespace zmpkit {

struct WrenchFrame {
  enum class Kind { kSensor, kLink, kWorldAtSensor, kWorld };
  Kind kind{Kind::kSensor};
  std::string link;  ///< kLink: the link's name
  auto operator<=>(const WrenchFrame&) const = default;
};

/// What `frame` on the wrench of `sensor` means; nullopt with `problem` saying what is allowed.
std::optional<WrenchFrame> ParseWrenchFrame(std::string_view frame, std::string_view sensor, std::string& problem);

/// "sensor frame", "link frame LLEG_ANKLE_R", "world axes at the sensor", "world (moment about the origin)".
std::string Describe(const WrenchFrame& frame);

/// The wrench (force, moment channels, both in `frame`) in the sensor frame about its origin,
/// sample by sample from the sensor pose `motion` (frames that need it; NaN where it is unknown)
/// or the sensor's fixed pose in its link `X_LS` (kLink, the sensor's own link).
void ExpressWrenchInSensorFrame(const Channel& force, const Channel& moment, const WrenchFrame& frame,
                                const RigidTransform& X_LS, const FootMotion& motion, Channel& F_S, Channel& M_S);

}  // namespace zmpkit
