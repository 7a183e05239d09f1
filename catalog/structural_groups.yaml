# Table 5: the 14 simple structural groups of general constraint one (5R loops, M = 0).
# Joints are numbered 1-5 along the loop. `printed` is the group's condition list as printed
# (decoded in docs/decoding.md). `relations` are the between-block relations (relations.yaml)
# under which the group's loops move with mobility n - 5: for the angular groups the one of
# Table 3; for the linear-angular groups the ones the project derived and certified.
# `column` is the group's column of Table 7 (angular, assigned from the visible first entries of
# the cells: a = P-P, b = P3-S, c = S3-P, d = S-S) or Table 8 (linear-angular, pairs (5,6)..(13,14)).
kind: structural_groups
entries:
  - id: sg-1
    number: 1
    class: angular
    condition: ang-1
    column: d
    blocks: [{kind: S, joints: [1, 2, 3]}, {kind: S, joints: [4, 5]}]
    relations: [ss-centre-distance]
    printed: ["a12 = a23 = a45 = 0", "a34 = a51", "d1 = d2 = d3", "d4 = d5"]
    confidence: high
    source: Table 5.1
  - id: sg-2
    number: 2
    class: angular
    condition: ang-2
    column: b
    blocks: [{kind: S, joints: [1, 2]}, {kind: P, joints: [3, 4, 5]}]
    relations: [sp-equal-height]
    printed: ["a12 = 0", "alpha34 = alpha45 = 0"]
    confidence: high
    source: Table 5.2
  - id: sg-3
    number: 3
    class: angular
    condition: ang-3
    column: c
    blocks: [{kind: S, joints: [1, 2, 3]}, {kind: P, joints: [4, 5]}]
    relations: [sp-equal-height]
    printed: ["a12 = a23 = 0", "alpha45 = 0", "d1 = d2 = d3"]
    confidence: high
    source: Table 5.3
  - id: sg-4
    number: 4
    class: angular
    condition: ang-4
    column: a
    blocks: [{kind: P, joints: [1, 2]}, {kind: P, joints: [3, 4, 5]}]
    relations: [pp-equal-twist]
    printed: ["alpha12 = 0", "alpha34 = alpha45 = 0"]
    confidence: high
    source: Table 5.4
  - id: sg-5
    number: 5
    class: linear-angular
    condition: lin-1
    column: a
    blocks: [{kind: L, joints: [1, 2, 3]}, {kind: P, joints: [4, 5]}]
    relations: [p-parallel-bennett-axis4, p-parallel-symmetry-plane]
    printed: ["a12/S(alpha12) = a23/S(alpha23)", "alpha45 = 0", "d1 = d2 = d3 = 0"]
    confidence: medium
    source: Table 5.5
  - id: sg-6
    number: 6
    class: linear-angular
    condition: lin-2
    column: a
    blocks: [{kind: L, joints: [1, 2]}, {kind: P, joints: [3, 4, 5]}]
    relations: [p-parallel-bennett-axis4, p-parallel-symmetry-plane]
    printed: ["alpha34 = alpha45 = 0", "d1 = d2 = 0"]
    confidence: medium
    source: Table 5.6
  - id: sg-7
    number: 7
    class: linear-angular
    condition: lin-3
    column: b
    blocks: [{kind: L, joints: [1, 2, 3]}, {kind: S, joints: [4, 5]}]
    relations: [s-point-on-bennett-axis4, s-point-on-symmetry-plane]
    printed: ["a12/S(alpha12) = a23/S(alpha23)", "(a or alpha)45 = 0", "d1 = d2 = d3 = 0", "d4 = d5"]
    confidence: medium
    source: Table 5.7
  - id: sg-8
    number: 8
    class: linear-angular
    condition: lin-4
    column: b
    blocks: [{kind: L, joints: [1, 2]}, {kind: S, joints: [3, 4, 5]}]
    relations: [s-point-on-bennett-axis4, s-point-on-symmetry-plane]
    printed: ["(a or alpha)34 = (a or alpha)45 = 0", "d1 = d2 = 0", "d3 = d4 = d5"]
    confidence: medium
    source: Table 5.8
  - id: sg-9
    number: 9
    class: linear-angular
    condition: lin-5
    column: c
    blocks: [{kind: S, joints: [1, 2, 3]}, {kind: T, joints: [4, 5]}]
    relations: [s-point-on-symmetry-plane]
    printed: ["a12 = a23 = 0", "d5 = 0", "alpha45 = pi/2", "d1 = d2 = d3"]
    confidence: medium
    source: Table 5.9
  - id: sg-10
    number: 10
    class: linear-angular
    condition: lin-6
    column: c
    blocks: [{kind: S, joints: [1, 2]}, {kind: T, joints: [3, 4, 5]}]
    relations: [s-point-on-symmetry-plane]
    printed: ["a12 = 0", "d4 = d5 = 0", "alpha34 = alpha45 = pi/2", "a34 = a45"]
    confidence: medium
    source: Table 5.10
  - id: sg-11
    number: 11
    class: linear-angular
    condition: lin-4
    column: d
    blocks: [{kind: S, joints: [1, 2, 3]}, {kind: L, joints: [4, 5]}]
    relations: [s-point-on-bennett-axis4, s-point-on-symmetry-plane]
    printed: ["a12 = a23 = 0", "d5 = 0"]
    confidence: medium
    source: Table 5.11
  - id: sg-12
    number: 12
    class: linear-angular
    condition: lin-3
    column: d
    blocks: [{kind: L, joints: [1, 2, 3]}, {kind: S, joints: [4, 5]}]
    relations: [s-point-on-bennett-axis4, s-point-on-symmetry-plane]
    printed: ["d1 = d2 = 0", "a12/S(alpha12) = a23/S(alpha23)", "a34 = (a23^2 + d3^2 tan^2(alpha12))^0.5"]
    confidence: medium
    note: >-
      As printed, a34 = (a23^2 + d3^2 tan^2(alpha12))^0.5 does not assemble or measures n - 6; the
      project's condition (relation s-point-on-bennett-axis4) has a12 in place of a23, which gives
      n - 5 and agrees with Eq. 26 (tests/design/test_departures.py).
    source: Table 5.12
  - id: sg-13
    number: 13
    class: linear-angular
    condition: lin-7
    column: e
    blocks: [{kind: L, joints: [1, 2, 3]}, {kind: L, joints: [4, 5]}]
    relations: [double-bennett-shared-axis]
    printed: ["d1 = d2 = d3 = 0", "d4 = d5 = 0", "a12/S(alpha12) = a23/S(alpha23)", "a23 = a34 = a45"]
    confidence: medium
    note: >-
      The bondings' conditions (relation double-bennett-shared-axis) have two assembly modes: as two
      Bennett linkages sharing an axis the loop moves with M = 2 (the witness is built so), the
      other closures of the same parameters move with M = 1 (tests/design/test_departures.py).
    source: Table 5.13
  - id: sg-14
    number: 14
    class: linear-angular
    condition: lin-8
    column: e
    blocks: [{kind: S, joints: [1, 2]}, {kind: L, joints: [3, 4, 5]}]
    relations: [s-point-on-bennett-axis4, s-point-on-symmetry-plane]
    printed: ["d1 = d2 = d3 = 0", "d4 = d5 = 0", "a12/S(alpha12) = a23/S(alpha23)", "a34/S(alpha34) = a45/S(alpha45)", "alpha12 = pi - alpha34", "alpha23 = pi/2"]
    confidence: medium
    source: Table 5.14
