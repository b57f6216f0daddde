#pragma once
/// @file
/// OpenHRP's robot PROTOs (Humanoid, Joint, Segment, ForceSensor, Gyro, AccelerationSensor) read
/// out of a parsed VRML scene graph into a RobotModel. Internal to the VRML loader; the rules
/// are OpenHRP's (hrplib/hrpModel ModelNodeSet.cpp and ModelLoaderUtil.cpp, summarised in
/// shared/reference/formats.md 2.1), and where OpenHRP is silent the choice is written here.
///
/// - The model's name is the Humanoid's DEF name (SampleRobot), else its `name` field ("sample"),
///   else the file's stem. Without a Humanoid, a bare top-level Joint tree (an arm) loads too.
/// - Links: one per Joint, named by the Joint's DEF name (OpenHRP's link name), else its `name`
///   field. X_PJ = (translation, rotation) in the parent link frame, composed with any Transform
///   between the two Joints; the link frame is the joint frame (X_JL = identity); axis_J =
///   jointAxis normalized, in the frame after `rotation` (as OpenHRP's Rs). Joint `center`,
///   `scale` and Transform `scale` are ignored with a warning (OpenHRP ignores them too).
/// - jointType: fixed, free (the root only), rotate, slide; crawler loads as fixed with a
///   warning; anything else is an error (OpenHRP would silently make it free).
/// - Mass: every Segment must write `mass` itself (a PROTO default of 0 would hide a forgotten
///   mass); centerOfMass and momentsOfInertia (row-major 3x3) may come from the PROTO defaults.
///   Segments of one link, each possibly inside Transforms, combine into one mass, CoM and
///   inertia about that CoM (parallel-axis theorem).
/// - q order: q_index = jointId. Moving joints without a jointId (-1) follow the largest id in
///   document order (a warning); gaps in the ids are closed keeping their order (a warning);
///   a jointId used twice is an error.
/// - Limits: llimit/ulimit[0] are the position limits; OpenHRP's lvlimit/uvlimit are a lower
///   (negative) and an upper velocity bound, and zmpkit keeps one symmetric bound,
///   velocity_limit = min(|lvlimit|, |uvlimit|) (the safe one when they differ).
///   effort_limit = |climit| * gearRatio * torqueConst when the PROTO declares climit.
/// - Sensors: ForceSensor, Gyro, AccelerationSensor in a Joint's subtree, on that Joint's link,
///   named by DEF (else a `name` field, else "<type><sensorId>"), X_LS = (translation,
///   rotation) composed with enclosing Transforms. VisionSensor and RangeSensor are not kept
///   (a note), but their child shapes are.
/// - Inline files are read relative to the including file, each once; their nodes sit where
///   the Inline is.

#include <optional>

#include "model/vrml/document_loader.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::vrml {

/// Builds the model from `document` (already parsed by `loader`, which also reads its Inlines).
/// Returns nullopt after reporting at least one error.
std::optional<RobotModel> BuildRobotModel(DocumentLoader& loader, const Document& document,
                                          const ModelLoadOptions& options, DiagnosticSink& sink);

}  // namespace zmpkit::vrml
