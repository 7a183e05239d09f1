# Table 6: end-effector chains without branch loops in lambda = 5; Me = 5 + sum(f) (Eq. 34).
kind: end_effector_chains
entries:
  - {id: ee-1, number: 1, name: Bare end effector, joints: 0, sum_f: 0, me: 5, source: "Table 6.1, Eq. 34"}
  - {id: ee-2, number: 2, name: End effector with one 1-DoF joint, joints: 1, sum_f: 1, me: 6, source: "Table 6.2, Eq. 34"}
  - {id: ee-3, number: 3, name: End effector with two 1-DoF joints, joints: 2, sum_f: 2, me: 7, source: "Table 6.3, Eq. 34"}
  - {id: ee-4, number: 4, name: End effector with three 1-DoF joints, joints: 3, sum_f: 3, me: 8, source: "Table 6.4, Eq. 34"}
  - {id: ee-5, number: 5, name: End effector with four 1-DoF joints, joints: 4, sum_f: 4, me: 9, source: "Table 6.5, Eq. 34"}
  - {id: ee-6, number: 6, name: End effector with five 1-DoF joints, joints: 5, sum_f: 5, me: 10, source: "Table 6.6, Eq. 34"}
