# The real iCub walk of ../shared/data/icub-diligent (DILIGENT-KIO, ICRA 2021: plain MATLAB arrays
# in a v7.3 MAT-file) mapped to zmpkit's roles. tests/io/mat_real_test.cpp and
# tests/cli/mat_cli_test.cpp analyse it with default options; tests/data/matlab/icub_reference.py
# computes the independent numbers they compare with.
zmpkit_trial: 1
name: icub-walking
format: matlab_v73
path: ../../../../shared/data/icub-diligent/walking.mat
robot: ../../../../shared/data/icub-diligent/model.urdf
# The feet log only F_z (lfForceZ, rfForceZ): no moments. Each is read as a force along the z of a
# sensor placed at the sole frame (l_sole/r_sole of the URDF: link l_foot at (0.0035, 0, 0.0145),
# rolled by pi), so the foot's CoP is *assumed* at the sole frame's origin (role
# foot_normal_force; every verb warns that it is assumed).
sensors:
  - {name: l_sole_fz, link: l_foot, translation: [0.0035, 0, 0.0145], rpy: [3.14159265359, 0, 0], side: left}
  - {name: r_sole_fz, link: r_foot, translation: [0.0035, 0, 0.0145], rpy: [3.14159265359, 0, 0], side: right}
# The URDF's soles are frames whose STL meshes are not shipped: the polygon is the bounding box of
# the sole skin's taxel frames (l_sole_skin_*, r_sole_skin_* in the URDF) in the sole frame, a
# slight underestimate of the real sole (icub_reference.py derives the same numbers).
soles:
  - {name: l_sole, link: l_foot, translation: [0.0035, 0, 0.0145], rpy: [3.14159265359, 0, 0], side: left,
     polygon: [[-0.0555767, -0.032368], [0.1121, -0.032368], [0.1121, 0.037254], [-0.0555767, 0.037254]]}
  - {name: r_sole, link: r_foot, translation: [0.0035, 0, 0.0145], rpy: [3.14159265359, 0, 0], side: right,
     polygon: [[-0.0555767, -0.037253], [0.1121, -0.037253], [0.1121, 0.032368], [-0.0555767, 0.032368]]}
# The estimator logs 26 joints; the URDF's wrists (6 of its 32) are not logged: held at 0.
fixed_joints: {l_wrist_prosup: 0, l_wrist_pitch: 0, l_wrist_yaw: 0, r_wrist_prosup: 0, r_wrist_pitch: 0, r_wrist_yaw: 0}
datasets:
  time: estimatorJointsTime  # Unix time [s]
  channels:
    # The joint order of upstream main.m's joints_list (the file's estimatorJointsOrdering, a MATLAB
    # string object, holds the same list).
    - dataset: estimatorJointsPos
      role: joint_positions
      components: [neck_pitch, neck_roll, neck_yaw, torso_pitch, torso_roll, torso_yaw, l_shoulder_pitch,
                   l_shoulder_roll, l_shoulder_yaw, l_elbow, r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw,
                   r_elbow, l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll, r_hip_pitch,
                   r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
    - dataset: estimatorJointsVel
      role: joint_velocities
      components: [neck_pitch, neck_roll, neck_yaw, torso_pitch, torso_roll, torso_yaw, l_shoulder_pitch,
                   l_shoulder_roll, l_shoulder_yaw, l_elbow, r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw,
                   r_elbow, l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll, r_hip_pitch,
                   r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]
    - {dataset: linkBasePos, role: base_position}                  # Vicon
    - {dataset: linkBaseRot, role: base_rpy}                       # Vicon roll, pitch, yaw [rad]
    - {dataset: lfForceZ, role: foot_normal_force, qualifier: l_sole_fz}
    - {dataset: rfForceZ, role: foot_normal_force, qualifier: r_sole_fz}
    - {dataset: lfPos, role: link_position, qualifier: l_sole}     # logged sole positions, checked against the kinematics
    - {dataset: rfPos, role: link_position, qualifier: r_sole}
    - {dataset: lfRot, role: other, qualifier: l_sole_rpy}
    - {dataset: rfRot, role: other, qualifier: r_sole_rpy}
    - {dataset: imuOmega, role: imu_angular_velocity, qualifier: root_link_imu_acc}
    - {dataset: imuAcc, role: imu_linear_acceleration, qualifier: root_link_imu_acc}
