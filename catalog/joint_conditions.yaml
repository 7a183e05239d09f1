# Table 1: structural bondings of joints (joint-axis conditions).
# block_kind: the code a block of joints with this condition carries in a chain
# (P parallel, S spherical / one common point, T skew-perpendicular, L arbitrary Bennett-type).
# `notation` writes a block of three joints of this kind in each style; `marks` holds the
# end-effector mark (after the joint it follows) and the text joining two blocks.
kind: joint_conditions
marks:
  ee: {ascii: "*", unicode: "\u2022"}
  join: "-"
entries:
  - id: parallel
    name: Parallel axes
    class: angular
    block_kind: P
    notation: {ascii: "[$$$]", unicode: "$\u0305$\u0305$\u0305"}
    source: Table 1
  - id: intersecting
    name: Axes intersecting in one point
    class: angular
    block_kind: S
    notation: {ascii: "($$$)", unicode: "($$$)"}
    source: Table 1
  - id: coincident
    name: Coincident axes
    class: angular
    block_kind: null
    notation: {ascii: "$=$", unicode: "$=$"}
    source: Table 1
  - id: skew-perpendicular
    name: Axes skew and perpendicular to each other
    class: linear-angular
    block_kind: T
    notation: {ascii: "<$$$>", unicode: "$\u22a5$\u22a5$"}
    source: Table 1
  - id: arbitrary
    name: Arbitrary axes with Bennett-type length-angle relations (a_ik / sin alpha_ik equal)
    class: linear-angular
    block_kind: L
    notation: {ascii: "{$$$}", unicode: "{$$$}"}
    source: Table 1
