# Table 9: the paper's four example manipulators (Section 8, design steps A-D).
# `conditions` are the joint-numbered conditions as printed; `blocks` are as decoded.
kind: example_manipulators
entries:
  - id: ex-9.1
    number: "9.1"
    class: angular
    group: sg-4
    ee_chain: ee-3
    mobility: 2
    notation: "[$$$$]-[$$$]"
    blocks: [{kind: P, joints: [1, 2, 3]}, {kind: P, joints: [4, 5, 6, 7]}]
    conditions: ["alpha12 = alpha23 = 0", "alpha17 = alpha34", "alpha45 = alpha56 = alpha67 = 0"]
    confidence: high
    source: Table 9.1
  - id: ex-9.2
    number: "9.2"
    class: angular
    group: sg-2
    ee_chain: ee-5
    mobility: 4
    notation: "[$$$$$]-($$$$)"
    blocks: [{kind: S, joints: [1, 2, 3, 4]}, {kind: P, joints: [5, 6, 7, 8, 9]}]
    conditions: ["a12 = a23 = a34 = 0", "d1 = d2 = d3 = d4", "alpha56 = alpha67 = alpha78 = alpha89 = 0"]
    confidence: high
    source: Table 9.2
  - id: ex-9.3
    number: "9.3"
    class: linear-angular
    group: sg-13
    ee_chain: ee-4
    mobility: 3
    notation: "{$$$$}-{$$$$}"
    blocks: [{kind: L, joints: [1, 2, 3, 4]}, {kind: L, joints: [5, 6, 7, 8]}]
    conditions: ["d1 = d2 = d3 = d4 = 0", "d5 = d6 = d7 = d8 = 0", "a12/S(alpha12) = a18/S(alpha18)", "a12 = a78", "a23 = a67", "a34 = a56", "alpha12 = alpha23 = alpha34", "alpha56 = alpha67 = alpha78"]
    ground: "$$$$-$$$$-$$$$-$$$$ (as printed)"
    confidence: low
    source: Table 9.3; Section 8 (C)
  - id: ex-9.4
    number: "9.4"
    class: linear-angular
    group: sg-12
    ee_chain: ee-6
    mobility: 5
    notation: "($$$$$)-{$$$$$}"
    blocks: [{kind: S, joints: [1, 2, 3, 4, 5]}, {kind: L, joints: [6, 7, 8, 9, 10]}]
    conditions: ["d1 = d2 = d3 = d4 = d5 = d6 = 0", "alpha12 = alpha23 = alpha34 = alpha45 = alpha56 = 0", "a10,9/S(alpha10,9) = a87/S(alpha87)", "a89 = 0", "a10,9 = (a87^2 + d7^2 tan^2(alpha10,9))^0.5", "alpha89 = 0"]
    ground: "($$$$$)-$$-$$$ (as printed)"
    confidence: low
    source: Table 9.4; Section 8 (D)
