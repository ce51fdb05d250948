tasks:
  - {id: a, command: gm, input: x.csv
