tasks:
  - {id: a, command: rspec, input: sine.csv, options: [--periods, "1:2:2"]}
  - {id: b, command: gm, input: sine.csv}
