# The paper's experiment (Table II): all four skills, every test object of each
# scenario, five randomised trials each, cluttered scenes (the scenarios'
# distractors), sensor noise on (the scenarios' default).
# gift run scenarios/paper.yaml --jobs 2 --out paper_run --json paper_run/results.json
description: "Paper sweep: D1-D4, all test objects, 5 trials each"
suite:
  - {scenario: d1_wipe.yaml, trials: 5}
  - {scenario: d2_draw.yaml, trials: 5}
  - {scenario: d3_stir.yaml, trials: 5}
  - {scenario: d4_button.yaml, trials: 5}
