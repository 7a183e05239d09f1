# Table 3: the four angular conditions of lambda = 5; each is a loop of two contiguous blocks.
kind: angular_conditions
entries:
  - {id: ang-1, number: 1, name: Two spheres with constant distance, blocks: [S, S], source: Table 3.1}
  - {id: ang-2, number: 2, name: Sphere on plane, blocks: [S, P], source: Table 3.2}
  - {id: ang-3, number: 3, name: Plane on sphere, blocks: [P, S], source: Table 3.3}
  - {id: ang-4, number: 4, name: Two planes with constant twist angle, blocks: [P, P], source: Table 3.4}
