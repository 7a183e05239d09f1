# The subspace of the whole catalog and the parameters of the project's bonding rule
# (README "Enumeration rule"; docs/decoding.md explains where each number comes from).
#   lambda        subspace number of every structural group and end-effector chain (Section 5)
#   loops         independent loops of a structural group (L = 1, Eq. 30)
#   min_block     a block of fewer joints is locked (lambda of a planar or spherical block: 3)
#   max_block     a block of more joints has a self-motion (2 x 3, the block form of Me <= 2 lambda)
#   min_mobility  a parallel manipulator has two legs with a motor in each (Section 1)
#   tables        the paper's table of bondings for each class of conditions (Section 8)
kind: bonding_rule
entries:
  - id: rule
    lambda: 5
    loops: 1
    min_block: 3
    max_block: 6
    min_mobility: 2
    tables: {angular: 7, linear-angular: 8}
    source: "Eqs. 27-30 and 34 (lambda = 5, L = 1); Section 1 (two legs); Tables 7-8; docs/decoding.md"
