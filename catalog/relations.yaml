# Between-block relations: how the two blocks of a loop must sit for it to move with mobility
# n - 5 (general constraint one). The angular ones restate Table 3; the linear-angular ones were
# derived by the project and checked numerically (docs/linear-angular.md): the paper prints only
# block conditions for its linear-angular groups, and loops built from them have mobility n - 6.
#   blocks    the kinds of the two blocks (either order)
#   la_size   size of the linear-angular block (null: any block of min_block..max_block joints)
#   tag       suffix of the ids of the bondings it builds (empty for the angular relations)
#   sentence  the relation; derivation: why the loop then has mobility n - 5
kind: relations
entries:
  - id: pp-equal-twist
    class: angular
    blocks: [P, P]
    la_size: null
    tag: ""
    sentence: >-
      Two blocks of parallel axes; the two links that join them have the same twist (the angle
      between the two block directions).
    derivation: >-
      A P block realises every planar motion normal to its direction (a 3-parameter subgroup);
      two such subgroups with different directions share the translations along their common
      perpendicular, so the loop keeps that one motion plus the blocks' own redundancy:
      1 + (a - 3) + (b - 3) = n - 5. Both junction links carry the angle between the two
      directions, so their twists agree or the loop does not assemble.
    source: "Table 3.4; Table 5.4; Table 9.1 (alpha17 = alpha34)"
  - id: sp-equal-height
    class: angular
    blocks: [S, P]
    la_size: null
    tag: ""
    sentence: >-
      A block of axes through one point and a block of parallel axes; the point has the same
      height along the parallel direction seen from either junction link.
    derivation: >-
      The S block realises every rotation about its point, the P block every planar motion
      normal to its direction; they share the rotations about the line through the point along
      that direction: 1 + (a - 3) + (b - 3) = n - 5. A planar chain keeps heights along its
      direction, so the point's height measured from both ends of the P block must agree.
    source: "Tables 3.2-3.3; Tables 5.2-5.3; Table 9.2"
  - id: ss-centre-distance
    class: angular
    blocks: [S, S]
    la_size: null
    tag: ""
    sentence: >-
      Two blocks of axes through two points; the distance of the points is the same measured in
      either junction link.
    derivation: >-
      Each S block realises every rotation about its point; the two rotation groups share the
      rotations about the line through both points: 1 + (a - 3) + (b - 3) = n - 5. Both
      junction links carry both points, so they must hold them at the same distance.
    source: "Table 3.1; Table 5.1 (a34 = a51)"
  - id: s-point-on-bennett-axis4
    class: linear-angular
    blocks: [L, S]
    la_size: 3
    tag: b
    sentence: >-
      The L3 block is three consecutive axes of a Bennett 4R (d = 0 on its middle joint,
      a/sin(alpha) equal on its two links) and the S block's point lies on that Bennett
      linkage's fourth axis.
    derivation: >-
      Along the Bennett motion the L3 chain turns its last link relative to its first about
      the fourth axis X, a 1-parameter motion; the S block realises every rotation about its
      point p. The two share a curve exactly when rotations about X are rotations about p, that
      is when p lies on X: mobility 1 + (k - 3) = n - 5. With p off X they meet in isolated
      poses and the L3 joints lock (n - 6). Waldron's spherical-Bennett hybrid is p at the foot
      of X; the paper's Eq. (26) is p anywhere on X.
    source: "derived; Table 5.7, 5.8, 5.11, 5.12, 5.14; Table 2 rows 4 and 6 (Waldron, Eq. 26)"
  - id: p-parallel-bennett-axis4
    class: linear-angular
    blocks: [L, P]
    la_size: 3
    tag: b
    sentence: >-
      The L3 block is three consecutive axes of a Bennett 4R and the P block's axes are parallel
      to that Bennett linkage's fourth axis (their positions are free).
    derivation: >-
      The Bennett motion of the L3 chain is a rotation about the fourth axis X; the P block
      realises every planar motion normal to its direction u, which contains the rotations
      about X exactly when u is parallel to X: mobility 1 + (k - 3) = n - 5; with u tilted the
      sets meet in isolated poses (n - 6).
    source: "derived; Table 5.5, 5.6"
  - id: s-point-on-symmetry-plane
    class: linear-angular
    blocks: [L, S]
    also_blocks: [T, S]
    la_size: 3
    tag: m
    sentence: >-
      The three linear-angular axes are mirror-symmetric in a plane (the middle axis in it, the
      third the mirror image of the first: a12 = a23, d2 = 0, alpha23 = -alpha12 in signed
      twists; every skew-perpendicular T3 block is such a triple) and the S block's point lies
      in that plane.
    derivation: >-
      Reflection in the plane swaps the first and last axes and the two junction links; with
      the point in the plane the mirror-symmetric poses of the three-axis chain keep its last
      link turning about the point, a 1-parameter family (not a Bennett motion); the S block
      follows it with k - 3 motions to spare: n - 5. Off the plane, or without the symmetry,
      n - 6; with both twists of the same sign the only motion is the idle one with the first
      and last axes coaxial. Harrisberger's sphero-orthogonal hybrid is the T3 case.
    source: "derived; Table 5.9, 5.10 (T3), 5.7, 5.8, 5.11, 5.12, 5.14 (L3); Table 2 rows 3 and 5"
  - id: p-parallel-symmetry-plane
    class: linear-angular
    blocks: [L, P]
    also_blocks: [T, P]
    la_size: 3
    tag: m
    sentence: >-
      The three linear-angular axes are mirror-symmetric in a plane as above and the P block's
      axes are parallel to that plane.
    derivation: >-
      The reflection keeps every plane normal to a direction u lying in the symmetry plane, so
      the mirror-symmetric poses move the last link of the triple in planes normal to u, a
      1-parameter planar motion the P block follows with k - 3 motions to spare: n - 5. P axes
      normal to the plane are only infinitesimally mobile; tilted, n - 6.
    source: "derived; Table 5.5, 5.6"
  - id: double-bennett-shared-axis
    class: linear-angular
    blocks: [L, L]
    la_size: 3
    tag: bb
    sentence: >-
      The L3 block is three axes of a Bennett 4R A; the L4 block is the four axes of a second
      Bennett 4R B whose end axis next to the L3 block is A's fourth axis.
    derivation: >-
      The L3 chain turns its last link about A's fourth axis X; the first three joints of the
      L4 block turn B's last link about B's fourth axis, which is the line of the shared joint
      on X, and that joint turns about the same line: everything closes about X with A's
      parameter, B's parameter and the shared joint's angle tied by one equation: mobility
      2 = n - 5 for n = 7. It does not grow: a longer block would need a second joint on X, an
      idle coaxial pair.
    source: "derived; Table 5.13"
