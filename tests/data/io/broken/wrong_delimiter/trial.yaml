zmpkit_trial: 1
files:
  - path: a.csv
    delimiter: ","
    time: t
    channels:
      - {role: com_position, columns: [x, y]}
