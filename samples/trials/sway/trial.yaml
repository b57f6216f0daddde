# zmpkit trial manifest (docs/formats.md)
zmpkit_trial: 1
name: sway
format: zmpkit_csv
robot: ../../robot/zmpbot.wrl
sensors:
  - name: lfsensor
    link: LLEG_ANKLE_R
    translation: [0, 0, -0.06]
    rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]
  - name: rfsensor
    link: RLEG_ANKLE_R
    translation: [0, 0, -0.06]
    rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]
soles:
  - name: left
    link: LLEG_ANKLE_R
    translation: [0.02, 0, -0.09999999999999999]
    rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]
    polygon:
      - [-0.11, -0.06]
      - [0.11, -0.06]
      - [0.11, 0.06]
      - [-0.11, 0.06]
  - name: right
    link: RLEG_ANKLE_R
    translation: [0.02, 0, -0.09999999999999999]
    rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]
    polygon:
      - [-0.11, -0.06]
      - [0.11, -0.06]
      - [0.11, 0.06]
      - [-0.11, 0.06]
settings:
  gravity: 9.80665
  zmp_plane_height: 0
  fixed_base: false
files:
  - path: trial.csv
    delimiter: ","
    header: true
    time:
      column: t
      unit: s
    stamp_ns: stamp_ns
    channels:
      - role: joint_positions
        source: zmpkit simulate (MuJoCo)
        columns: [joint_positions.LLEG_HIP_Y, joint_positions.LLEG_HIP_R, joint_positions.LLEG_HIP_P, joint_positions.LLEG_KNEE_P, joint_positions.LLEG_ANKLE_P, joint_positions.LLEG_ANKLE_R, joint_positions.RLEG_HIP_Y, joint_positions.RLEG_HIP_R, joint_positions.RLEG_HIP_P, joint_positions.RLEG_KNEE_P, joint_positions.RLEG_ANKLE_P, joint_positions.RLEG_ANKLE_R]
        components: [LLEG_HIP_Y, LLEG_HIP_R, LLEG_HIP_P, LLEG_KNEE_P, LLEG_ANKLE_P, LLEG_ANKLE_R, RLEG_HIP_Y, RLEG_HIP_R, RLEG_HIP_P, RLEG_KNEE_P, RLEG_ANKLE_P, RLEG_ANKLE_R]
      - role: joint_torques
        source: zmpkit simulate (MuJoCo)
        columns: [joint_torques.LLEG_HIP_Y, joint_torques.LLEG_HIP_R, joint_torques.LLEG_HIP_P, joint_torques.LLEG_KNEE_P, joint_torques.LLEG_ANKLE_P, joint_torques.LLEG_ANKLE_R, joint_torques.RLEG_HIP_Y, joint_torques.RLEG_HIP_R, joint_torques.RLEG_HIP_P, joint_torques.RLEG_KNEE_P, joint_torques.RLEG_ANKLE_P, joint_torques.RLEG_ANKLE_R]
        components: [LLEG_HIP_Y, LLEG_HIP_R, LLEG_HIP_P, LLEG_KNEE_P, LLEG_ANKLE_P, LLEG_ANKLE_R, RLEG_HIP_Y, RLEG_HIP_R, RLEG_HIP_P, RLEG_KNEE_P, RLEG_ANKLE_P, RLEG_ANKLE_R]
      - role: base_position
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [base_position.x, base_position.y, base_position.z]
        components: [x, y, z]
      - role: base_rpy
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [base_rpy.roll, base_rpy.pitch, base_rpy.yaw]
        components: [roll, pitch, yaw]
      - role: foot_force
        qualifier: lfsensor
        frame: lfsensor
        source: zmpkit simulate (MuJoCo)
        columns: [foot_force:lfsensor.x, foot_force:lfsensor.y, foot_force:lfsensor.z]
        components: [x, y, z]
      - role: foot_moment
        qualifier: lfsensor
        frame: lfsensor
        source: zmpkit simulate (MuJoCo)
        columns: [foot_moment:lfsensor.x, foot_moment:lfsensor.y, foot_moment:lfsensor.z]
        components: [x, y, z]
      - role: foot_force
        qualifier: rfsensor
        frame: rfsensor
        source: zmpkit simulate (MuJoCo)
        columns: [foot_force:rfsensor.x, foot_force:rfsensor.y, foot_force:rfsensor.z]
        components: [x, y, z]
      - role: foot_moment
        qualifier: rfsensor
        frame: rfsensor
        source: zmpkit simulate (MuJoCo)
        columns: [foot_moment:rfsensor.x, foot_moment:rfsensor.y, foot_moment:rfsensor.z]
        components: [x, y, z]
      - role: planned_zmp
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [planned_zmp.x, planned_zmp.y, planned_zmp.z]
        components: [x, y, z]
      - role: planned_com
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [planned_com.x, planned_com.y, planned_com.z]
        components: [x, y, z]
      - role: planned_contact
        qualifier: lfsensor
        source: zmpkit simulate (MuJoCo)
        columns: [planned_contact:lfsensor.contact]
        components: [contact]
      - role: planned_contact
        qualifier: rfsensor
        source: zmpkit simulate (MuJoCo)
        columns: [planned_contact:rfsensor.contact]
        components: [contact]
      - role: true_cop
        qualifier: left
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [true_cop:left.x, true_cop:left.y, true_cop:left.z]
        components: [x, y, z]
      - role: true_cop
        qualifier: right
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [true_cop:right.x, true_cop:right.y, true_cop:right.z]
        components: [x, y, z]
      - role: true_cop
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [true_cop.x, true_cop.y, true_cop.z]
        components: [x, y, z]
      - role: true_com
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [true_com.x, true_com.y, true_com.z]
        components: [x, y, z]
      - role: link_position
        qualifier: LLEG_ANKLE_R
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [link_position:LLEG_ANKLE_R.x, link_position:LLEG_ANKLE_R.y, link_position:LLEG_ANKLE_R.z]
        components: [x, y, z]
      - role: link_position
        qualifier: RLEG_ANKLE_R
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [link_position:RLEG_ANKLE_R.x, link_position:RLEG_ANKLE_R.y, link_position:RLEG_ANKLE_R.z]
        components: [x, y, z]
      - role: other
        qualifier: q_command
        source: zmpkit simulate (MuJoCo)
        columns: [other:q_command.LLEG_HIP_Y, other:q_command.LLEG_HIP_R, other:q_command.LLEG_HIP_P, other:q_command.LLEG_KNEE_P, other:q_command.LLEG_ANKLE_P, other:q_command.LLEG_ANKLE_R, other:q_command.RLEG_HIP_Y, other:q_command.RLEG_HIP_R, other:q_command.RLEG_HIP_P, other:q_command.RLEG_KNEE_P, other:q_command.RLEG_ANKLE_P, other:q_command.RLEG_ANKLE_R]
        components: [LLEG_HIP_Y, LLEG_HIP_R, LLEG_HIP_P, LLEG_KNEE_P, LLEG_ANKLE_P, LLEG_ANKLE_R, RLEG_HIP_Y, RLEG_HIP_R, RLEG_HIP_P, RLEG_KNEE_P, RLEG_ANKLE_P, RLEG_ANKLE_R]
      - role: other
        qualifier: base_position_ref
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [other:base_position_ref.x, other:base_position_ref.y, other:base_position_ref.z]
        components: [x, y, z]
      - role: other
        qualifier: pattern_zmp
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [other:pattern_zmp.x, other:pattern_zmp.y, other:pattern_zmp.z]
        components: [x, y, z]
      - role: other
        qualifier: sensor_zmp
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [other:sensor_zmp.x, other:sensor_zmp.y, other:sensor_zmp.z]
        components: [x, y, z]
      - role: other
        qualifier: stabilizer_offset
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [other:stabilizer_offset.x, other:stabilizer_offset.y]
        components: [x, y]
      - role: other
        qualifier: true_normal_force
        frame: W
        source: zmpkit simulate (MuJoCo)
        columns: [other:true_normal_force.lfsensor, other:true_normal_force.rfsensor]
        components: [lfsensor, rfsensor]
