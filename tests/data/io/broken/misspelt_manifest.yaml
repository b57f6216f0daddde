zmpkit_trial: 1
sensors:
  - name: lfsensor
    link: LLEG_ANKLE_R
    rpy: [0, 0, 90]
    rpy_units: deg
files:
  - path: a.csv
    time: t
    channels:
      - {role: base_rpy, columns: [a, b, c], components: [rz, ry, rz]}
      - {role: foot_force, qualifier: lfsensor, frame: W, columns: [d, e, f], componets: [x, y, z]}
