zmpkit_trial: 1
files: [ {path: a.csv
