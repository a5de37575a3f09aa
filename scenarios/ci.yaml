# A small sweep for the test suite: one trial of two test objects per skill.
# gift run scenarios/ci.yaml --out DIR --json DIR/results.json
description: "CI: 2 objects x 1 trial per skill"
suite:
  - {scenario: d1_wipe.yaml, trials: 1, test_objects: [blocks_01, blocks_04]}
  - {scenario: d2_draw.yaml, trials: 1, test_objects: [markers_04, markers_01]}
  - {scenario: d3_stir.yaml, trials: 1, test_objects: [bottles_01, bottles_05]}
  - {scenario: d4_button.yaml, trials: 1, test_objects: [button_boxes_01, button_boxes_02]}
